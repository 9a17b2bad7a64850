#include "io/atomic_file.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>

#include <unistd.h>

#include "core/error.h"

namespace vkmorph {

std::filesystem::path temporaryPath(const std::filesystem::path& path, const char* suffix) {
    std::filesystem::path temporary = path;
    temporary += ".tmp-" + std::to_string(::getpid()) + suffix;
    return temporary;
}

void writeFileAtomic(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
    AtomicFile file(path);
    file.write(bytes.data(), bytes.size());
    file.commit();
}

AtomicFile::AtomicFile(std::filesystem::path path) : path_(std::move(path)), temporary_(temporaryPath(path_)) {
    file_ = std::fopen(temporary_.c_str(), "wb");
    if (!file_) fail("cannot create the file", errno);
}

AtomicFile::~AtomicFile() {
    if (file_) {
        std::fclose(file_);
        std::remove(temporary_.c_str());
    }
}

void AtomicFile::fail(const char* what, int error) {
    if (file_) std::fclose(file_);
    file_ = nullptr;
    std::remove(temporary_.c_str());
    // A place the user may not write (no permission, a read-only file system) is the path given that is wrong: an
    // input error, as the commands that check their output directory first report it.
    const bool badPath = error == EACCES || error == EROFS || error == EPERM;
    throw Error(badPath ? ErrorKind::Input : ErrorKind::Runtime,
                path_.string() + ": " + what + ": " + std::strerror(error));
}

void AtomicFile::write(const void* bytes, std::size_t size) {
    if (size > 0 && std::fwrite(bytes, 1, size, file_) != size) fail("cannot write the file", errno);
}

void AtomicFile::commit() {
    // fclose flushes: a full disk often shows only here.
    std::FILE* file = file_;
    file_ = nullptr;
    if (std::fclose(file) != 0) {
        file_ = nullptr;
        int error = errno;
        std::remove(temporary_.c_str());
        throw Error(ErrorKind::Runtime, path_.string() + ": cannot write the file: " + std::strerror(error));
    }
    if (std::rename(temporary_.c_str(), path_.c_str()) != 0) fail("cannot rename the finished file into place", errno);
}

void removeStaleTemporaries(const std::filesystem::path& directory, const std::string& ending) {
    namespace fs = std::filesystem;
    std::error_code error;
    fs::directory_iterator entries(directory.empty() ? fs::path(".") : directory, error);
    if (error) return;
    const std::string marker = ending + ".tmp-";
    for (const fs::directory_entry& entry : entries) {
        const std::string name = entry.path().filename().string();
        const std::size_t at = name.rfind(marker);
        if (at == std::string::npos || at + marker.size() == name.size()) continue;
        const std::string digits = name.substr(at + marker.size());
        if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) continue;
        const pid_t pid = static_cast<pid_t>(std::stol(digits));
        // Only a writer that is gone: a running one (or another process that now has its number) is left alone.
        if (pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH) fs::remove(entry.path(), error);
    }
}

} // namespace vkmorph
