// Line-by-line reading of the text mesh formats (PLY's header and ASCII body, ASCII STL, OFF): lines ended by
// "\n", "\r\n" or a lone "\r", numbered from 1, split into whitespace-separated tokens.
#pragma once

#include <cstddef>
#include <cstring>
#include <string_view>
#include <vector>

namespace vkmorph {

// Where the first "\r" or "\n" at or after `pos` is, npos for none: what text.find_first_of("\r\n", pos) returns,
// at memchr's speed rather than a call per byte.
inline std::size_t findLineEnd(std::string_view text, std::size_t pos) {
    if (pos >= text.size()) return std::string_view::npos;
    const char* begin = text.data() + pos;
    const std::size_t rest = text.size() - pos;
    const void* newline = std::memchr(begin, '\n', rest);
    const std::size_t span = newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - begin) : rest;
    const void* carriage = std::memchr(begin, '\r', span);
    if (carriage) return pos + static_cast<std::size_t>(static_cast<const char*>(carriage) - begin);
    return newline ? pos + span : std::string_view::npos;
}

class TextLines {
public:
    explicit TextLines(std::string_view text, std::size_t pos = 0) : text_(text), pos_(pos) {}

    // The next line (without its end), false at the end of the text. `line()` is then its number.
    bool next(std::string_view& out) {
        if (pos_ >= text_.size()) return false;
        std::size_t end = findLineEnd(text_, pos_);
        if (end == std::string_view::npos) end = text_.size();
        out = text_.substr(pos_, end - pos_);
        pos_ = end + (text_.substr(end, 2) == "\r\n" ? 2 : 1);
        ++line_;
        return true;
    }
    // The next line with tokens: blank lines, and lines whose first token starts with `comment` (when not 0), are
    // skipped. False at the end of the text.
    bool nextTokens(std::vector<std::string_view>& tokens, char comment = 0) {
        std::string_view text;
        while (next(text)) {
            split(text, tokens);
            if (!tokens.empty() && !(comment && tokens[0][0] == comment)) return true;
        }
        tokens.clear();
        return false;
    }
    std::size_t line() const { return line_; }
    std::size_t offset() const { return pos_; } // of the next line's first byte

    static void split(std::string_view text, std::vector<std::string_view>& tokens) {
        tokens.clear();
        std::size_t i = 0;
        while (i < text.size()) {
            while (i < text.size() && isSpace(text[i])) ++i;
            const std::size_t start = i;
            while (i < text.size() && !isSpace(text[i])) ++i;
            if (i > start) tokens.push_back(text.substr(start, i - start));
        }
    }

private:
    static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }
    std::string_view text_;
    std::size_t pos_ = 0;
    std::size_t line_ = 0;
};

} // namespace vkmorph
