#include "io/output_location.h"

#include <cstring>
#include <string>
#include <system_error>

#include <unistd.h>

#include "core/error.h"

namespace vkmorph {
namespace fs = std::filesystem;

void checkOutputDirectory(const fs::path& directory) {
    const fs::path wanted = directory.empty() ? fs::path(".") : directory;
    fs::path existing = wanted;
    std::error_code error;
    fs::file_status status = fs::status(existing, error);
    // Walk up to the part of the path that exists: that is where the missing directories would be created.
    // (A path through a regular file, "file.txt/sub", reads as not found too, and ends at file.txt.)
    while (status.type() == fs::file_type::not_found) {
        fs::path parent = existing.parent_path();
        if (parent == existing || existing == ".") break;
        existing = parent.empty() ? fs::path(".") : parent;
        status = fs::status(existing, error);
    }
    if (status.type() == fs::file_type::none || status.type() == fs::file_type::not_found)
        throw Error(ErrorKind::Input, existing.string() + ": " + error.message());
    if (!fs::is_directory(status)) {
        std::string problem = existing == wanted ? "exists and is not a directory"
                                                 : "is not a directory, so " + wanted.string() + " cannot be created";
        throw Error(ErrorKind::Input, existing.string() + ": " + problem);
    }
    if (::access(existing.c_str(), W_OK | X_OK) != 0)
        throw Error(ErrorKind::Input, existing.string() + ": cannot write in this directory: " + std::strerror(errno));
}

void createOutputDirectory(const fs::path& directory) {
    if (directory.empty()) return;
    std::error_code error;
    fs::create_directories(directory, error);
    if (error)
        throw Error(ErrorKind::Runtime, directory.string() + ": cannot create the directory: " + error.message());
}

} // namespace vkmorph
