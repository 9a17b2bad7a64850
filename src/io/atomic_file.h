// Files that appear whole or not at all: written under a temporary name beside the target, then renamed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace vkmorph {

// Writes `bytes` to `path` atomically. On any failure (disk full, no permission) the temporary file is removed,
// `path` is left as it was, and a vkmorph::Error names the file and the reason: of kind Input where the path may not
// be written (no permission, a read-only file system), Runtime otherwise (disk full, a directory gone).
void writeFileAtomic(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);

// Removes the temporary files "NAME<ending>.tmp-PID" that writeFileAtomic left in `directory` when its process was
// killed (SIGKILL) before it could: those of processes that no longer run. Errors are ignored.
void removeStaleTemporaries(const std::filesystem::path& directory, const std::string& ending);

} // namespace vkmorph
