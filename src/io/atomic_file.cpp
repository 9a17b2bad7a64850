#include "io/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include <unistd.h>

#include "core/error.h"

namespace vkmorph {

void writeFileAtomic(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
    std::filesystem::path temporary = path;
    temporary += ".tmp-" + std::to_string(::getpid());

    auto fail = [&](const char* what, int error) {
        std::remove(temporary.c_str());
        throw Error(ErrorKind::Runtime, path.string() + ": " + what + ": " + std::strerror(error));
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

} // namespace vkmorph
