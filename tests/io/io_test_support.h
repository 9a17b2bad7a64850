// Small helpers for the io tests: a scratch directory, frames of known content, capturing a vkmorph::Error.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/error.h"
#include "core/image.h"

namespace vkmorph::test {

// A fresh empty directory under the system's temporary directory, removed again at the end of the test.
struct ScratchDir {
    std::filesystem::path path;
    explicit ScratchDir(const std::string& name)
        : path(std::filesystem::temp_directory_path() /
               ("vkmorph-io-" + name + "-" + std::to_string(::getpid()))) {
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~ScratchDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path, ignored);
    }
    std::filesystem::path operator/(const std::string& relative) const { return path / relative; }
    std::size_t entryCount() const {
        std::size_t n = 0;
        for (auto it = std::filesystem::recursive_directory_iterator(path); it != decltype(it)(); ++it) ++n;
        return n;
    }
};

inline RgbaImage solidFrame(std::uint32_t width, std::uint32_t height, std::uint8_t r, std::uint8_t g,
                            std::uint8_t b, std::uint8_t a = 255) {
    RgbaImage image{.width = width, .height = height};
    for (std::size_t i = 0; i < std::size_t(width) * height; ++i) image.pixels.insert(image.pixels.end(), {r, g, b, a});
    return image;
}

// A frame where every pixel differs from its neighbours and from the same pixel of other seeds.
inline RgbaImage patternFrame(std::uint32_t width, std::uint32_t height, std::uint32_t seed) {
    RgbaImage image{.width = width, .height = height};
    for (std::uint32_t y = 0; y < height; ++y)
        for (std::uint32_t x = 0; x < width; ++x)
            image.pixels.insert(image.pixels.end(), {std::uint8_t(x * 7 + seed * 31), std::uint8_t(y * 13 + seed),
                                                     std::uint8_t((x ^ y) * 3 + seed * 5), 255});
    return image;
}

// The vkmorph::Error `action` throws, or nothing when it throws none.
template <class Action> std::optional<Error> errorOf(Action&& action) {
    try {
        action();
    } catch (const Error& error) {
        return error;
    }
    return std::nullopt;
}

} // namespace vkmorph::test
