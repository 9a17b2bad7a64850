// The one error type vkmorph throws. Whatever can go wrong at run time (bad input, no device, out of memory)
// is reported as a vkmorph::Error; what cannot happen is an assert.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace vkmorph {

enum class ErrorKind {
    Input,   // a file or value the user gave is wrong (exit code 2)
    Usage,   // the command line itself is wrong (exit code 2)
    Device,  // Vulkan failed: no device, missing feature, device lost, out of memory (exit code 1)
    Runtime, // anything else that failed while working: I/O, disk full (exit code 1)
};

class Error : public std::runtime_error {
public:
    Error(ErrorKind kind, const std::string& message, int vkResult = 0)
        : std::runtime_error(message), kind_(kind), vkResult_(vkResult) {}

    ErrorKind kind() const { return kind_; }
    // The VkResult that caused a Device error, 0 (VK_SUCCESS) otherwise.
    int vkResult() const { return vkResult_; }
    // 2 for input and usage errors, 1 for runtime failures: the CLI's exit code.
    int exitCode() const { return kind_ == ErrorKind::Input || kind_ == ErrorKind::Usage ? 2 : 1; }

private:
    ErrorKind kind_;
    int vkResult_;
};

// "file:line: problem" (line 0 means the line is not known, and is left out).
inline Error inputError(const std::string& file, std::size_t line, const std::string& problem) {
    std::string where = file;
    if (line > 0) where += ":" + std::to_string(line);
    return Error(ErrorKind::Input, where + ": " + problem);
}

} // namespace vkmorph
