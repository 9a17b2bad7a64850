#include "io/file_pattern.h"

#include <cctype>

#include "core/error.h"

namespace vkmorph {
namespace {

constexpr int kMaxWidth = 99; // 2 digits

[[noreturn]] void refuse(const std::string& text, const std::string& problem) {
    throw Error(ErrorKind::Usage, "output pattern \"" + text + "\": " + problem +
                                      " (the frame number is written as %d, %04d, ...; a literal % as %%)");
}

} // namespace

FilePattern::FilePattern(const std::string& text) : text_(text) {
    std::string* literal = &prefix_;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '%') {
            *literal += text[i];
            continue;
        }
        std::size_t start = i++;
        if (i < text.size() && text[i] == '%') {
            *literal += '%';
            continue;
        }
        bool zero = i < text.size() && text[i] == '0';
        if (zero) ++i;
        int width = 0;
        std::size_t digits = 0;
        while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) {
            width = width * 10 + (text[i++] - '0');
            ++digits;
        }
        if (i >= text.size()) refuse(text, "ends in an incomplete conversion \"" + text.substr(start) + "\"");
        char conversion = text[i];
        std::string spelled = text.substr(start, i - start + 1);
        if (conversion != 'd' && conversion != 'i' && conversion != 'u')
            refuse(text, "\"" + spelled + "\" is not allowed");
        if (digits > 2 || width > kMaxWidth) refuse(text, "\"" + spelled + "\": the width is at most 2 digits");
        if (numbered_) refuse(text, "has more than one frame-number conversion; give exactly one");
        if (text.find('/', i) != std::string::npos)
            refuse(text, "the frame number must be in the file name, not in a directory name");
        numbered_ = true;
        zeroPad_ = zero;
        width_ = width;
        literal = &suffix_;
    }
    // Without a conversion all of the text is one literal; keep it in suffix_ so expand() needs no special case.
    if (!numbered_) std::swap(prefix_, suffix_);
}

std::optional<std::uint32_t> FilePattern::indexOf(const std::filesystem::path& file) const {
    const std::string name = file.string();
    if (!numbered_) return name == suffix_ ? std::optional<std::uint32_t>(0) : std::nullopt;
    if (name.size() <= prefix_.size() + suffix_.size() || !name.starts_with(prefix_) || !name.ends_with(suffix_))
        return std::nullopt;
    const std::string number = name.substr(prefix_.size(), name.size() - prefix_.size() - suffix_.size());
    const std::size_t digits = number.find_first_not_of(' ');
    if (digits == std::string::npos || number.size() - digits > 9 ||
        number.find_first_not_of("0123456789", digits) != std::string::npos)
        return std::nullopt;
    const auto index = static_cast<std::uint32_t>(std::stoul(number.substr(digits)));
    return expand(index) == file ? std::optional<std::uint32_t>(index) : std::nullopt;
}

std::filesystem::path FilePattern::expand(std::uint32_t index) const {
    if (!numbered_) return suffix_;
    std::string number = std::to_string(index);
    if (int(number.size()) < width_) number.insert(0, std::size_t(width_) - number.size(), zeroPad_ ? '0' : ' ');
    return prefix_ + number + suffix_;
}

} // namespace vkmorph
