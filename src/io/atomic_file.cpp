#include "io/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include <csignal>
#include <filesystem>

#include <unistd.h>

#include "core/error.h"

namespace vkmorph {

void writeFileAtomic(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
    std::filesystem::path temporary = path;
    temporary += ".tmp-" + std::to_string(::getpid());

    auto fail = [&](const char* what, int error) {
        std::remove(temporary.c_str());
        // A place the user may not write (no permission, a read-only file system) is the path given that is wrong:
        // an input error, as the commands that check their output directory first report it.
        const bool badPath = error == EACCES || error == EROFS || error == EPERM;
        throw Error(badPath ? ErrorKind::Input : ErrorKind::Runtime, path.string() + ": " + what + ": " +
                                                                         std::strerror(error));
    };
    std::FILE* file = std::fopen(temporary.c_str(), "wb");
    if (!file) fail("cannot create the file", errno);
    bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
    int writeError = errno;
    // fclose flushes: a full disk often shows only here.
    if (std::fclose(file) != 0 && written) {
        written = false;
        writeError = errno;
    }
    if (!written) fail("cannot write the file", writeError);
    if (std::rename(temporary.c_str(), path.c_str()) != 0) fail("cannot rename the finished file into place", errno);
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
