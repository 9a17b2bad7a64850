// Output file names with a frame number in them: "out/f_%04d.png" -> out/f_0000.png, out/f_0001.png, ...
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace vkmorph {

// A printf-like file name pattern, parsed by vkmorph itself (never handed to printf): literal text, "%%" for a
// literal '%', and at most one frame-number conversion "%d", "%i" or "%u" with an optional '0' flag and a width of
// at most 2 digits ("%04d", "%5d"). Anything else after a '%' ("%s", "%n", "%x", "%-4d", a lone trailing '%') is
// refused, as is a conversion in a directory name (one directory per frame is never what was meant).
class FilePattern {
public:
    // Parses `text`; throws vkmorph::Error (Usage) naming the pattern and the problem.
    explicit FilePattern(const std::string& text);

    // Whether the pattern has a frame-number conversion; without one every frame gets the same name.
    bool numbered() const { return numbered_; }
    // The file name of frame `index`.
    std::filesystem::path expand(std::uint32_t index) const;
    // The frame whose file name is `file` (exactly as expand() writes it), if any.
    std::optional<std::uint32_t> indexOf(const std::filesystem::path& file) const;
    // The pattern as given, for messages.
    const std::string& text() const { return text_; }

private:
    std::string text_;
    std::string prefix_; // literal text before the conversion, "%%" already unescaped
    std::string suffix_; // literal text after it (all of the text when there is no conversion)
    bool numbered_ = false;
    bool zeroPad_ = false;
    int width_ = 0;
};

} // namespace vkmorph
