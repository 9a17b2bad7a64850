// The one error type vkmorph throws. Whatever can go wrong at run time (bad input, no device, out of memory)
// is reported as a vkmorph::Error; what cannot happen is an assert. Standard headers only (the public header
// carries it).
#pragma once
#ifndef VKMORPH_CORE_ERROR_H
#define VKMORPH_CORE_ERROR_H

#include <cstddef>
#include <stdexcept>
#include <string>

// What the library exports when built as a shared library (the rest is hidden).
#ifndef VKMORPH_API
#define VKMORPH_API __attribute__((visibility("default")))
#endif

namespace vkmorph {

enum class ErrorKind {
    Input,   // a file or value the user gave is wrong (exit code 2)
    Usage,   // a setting or the call itself is wrong (exit code 2)
    Device,  // Vulkan failed: no device, missing feature, device lost, out of memory (exit code 1)
    Runtime, // anything else that failed while working: I/O, disk full (exit code 1)
};

class VKMORPH_API Error : public std::runtime_error {
public:
    Error(ErrorKind kind, const std::string& message, int vkResult = 0)
        : std::runtime_error(message), kind_(kind), vkResult_(vkResult) {}
    // A bad value of one setting: what() is "setting: problem".
    Error(ErrorKind kind, const std::string& setting, const std::string& problem)
        : std::runtime_error(setting + ": " + problem), kind_(kind), vkResult_(0), setting_(setting),
          problem_(problem) {}

    ErrorKind kind() const { return kind_; }
    // The VkResult that caused a Device error, 0 (VK_SUCCESS) otherwise.
    int vkResult() const { return vkResult_; }
    // 2 for input and usage errors, 1 for runtime failures: the CLI's exit code.
    int exitCode() const { return kind_ == ErrorKind::Input || kind_ == ErrorKind::Usage ? 2 : 1; }
    // The settings field whose value is wrong, as spelt in the API ("edgeWidth", "camera.fovDegrees"); empty when
    // the error is not about one setting. problem() is the message without the name.
    const std::string& setting() const { return setting_; }
    const std::string& problem() const { return problem_; }

private:
    ErrorKind kind_;
    int vkResult_;
    std::string setting_, problem_;
};

// A Usage Error about one setting.
inline Error settingError(const std::string& setting, const std::string& problem) {
    return Error(ErrorKind::Usage, setting, problem);
}

// "file:line: problem" (line 0 means the line is not known, and is left out).
inline Error inputError(const std::string& file, std::size_t line, const std::string& problem) {
    std::string where = file.empty() ? "a mesh without a name" : file;
    if (line > 0) where += ":" + std::to_string(line);
    return Error(ErrorKind::Input, where + ": " + problem);
}

} // namespace vkmorph

#endif // VKMORPH_CORE_ERROR_H
