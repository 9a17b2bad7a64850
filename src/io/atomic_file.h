// Files that appear whole or not at all: written under a temporary name beside the target, then renamed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>

namespace vkmorph {

// Writes `bytes` to `path` atomically. On any failure (disk full, no permission) the temporary file is removed,
// `path` is left as it was, and a vkmorph::Error of kind Runtime names the file and the reason.
void writeFileAtomic(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);

} // namespace vkmorph
