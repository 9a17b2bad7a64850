// Checks that output can go to a directory before anything is written, and creates the directory when the first
// file is written: a run that fails before its first frame leaves nothing behind.
#pragma once

#include <filesystem>

namespace vkmorph {

// Checks, creating nothing, that `directory` is an existing writable directory or can be created: its nearest
// existing ancestor is a writable directory. An empty path means the current directory. Throws vkmorph::Error
// (Input) naming the path and the problem ("out.png: exists and is not a directory").
void checkOutputDirectory(const std::filesystem::path& directory);

// Creates `directory` and its missing parents (nothing when it exists or is empty). Throws vkmorph::Error (Runtime).
void createOutputDirectory(const std::filesystem::path& directory);

} // namespace vkmorph
