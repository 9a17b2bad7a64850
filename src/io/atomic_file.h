// Files that appear whole or not at all: written under a temporary name beside the target, then renamed.
#pragma once

#include <cstdint>
#include <cstdio>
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

// The temporary name writeFileAtomic and AtomicFile write `path` under: "path.tmp-PID" (+ `suffix`).
std::filesystem::path temporaryPath(const std::filesystem::path& path, const char* suffix = "");

// A file written piece by piece that appears whole at commit() or not at all: until then it is a temporary file
// beside the target, removed by the destructor if commit() was never reached.
class AtomicFile {
public:
    // Creates the temporary file (not its directory); a vkmorph::Error, of the kinds writeFileAtomic gives, when it
    // cannot.
    explicit AtomicFile(std::filesystem::path path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    // Appends bytes; throws (Runtime, naming the file) on a failed write.
    void write(const void* bytes, std::size_t size);
    // Closes, flushing, and renames the file into place; throws on failure (and the temporary file is removed).
    void commit();
    const std::filesystem::path& path() const { return path_; }
    // The open temporary file, for a writer of its own (StreamSink); commit() still closes it.
    std::FILE* stream() const { return file_; }

private:
    [[noreturn]] void fail(const char* what, int error);
    std::filesystem::path path_, temporary_;
    std::FILE* file_ = nullptr;
};

} // namespace vkmorph
