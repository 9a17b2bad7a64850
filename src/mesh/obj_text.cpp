#include "mesh/obj_text.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>

#include "core/error.h"
#include "mesh/text_lines.h"

namespace vkmorph {
namespace {

void appendUtf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

std::size_t lineOf(std::string_view text, std::size_t offset) {
    return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

// `body` is the text after the BOM.
std::string transcodeUtf16(std::string_view body, bool bigEndian, const std::string& sourceName) {
    auto unit = [&](std::size_t i) {
        const auto hi = static_cast<unsigned char>(body[bigEndian ? i : i + 1]);
        const auto lo = static_cast<unsigned char>(body[bigEndian ? i + 1 : i]);
        return static_cast<std::uint32_t>(hi << 8 | lo);
    };
    const std::size_t units = body.size() / 2;
    std::string out;
    out.reserve(units);
    for (std::size_t u = 0; u < units; ++u) {
        std::uint32_t cp = unit(2 * u);
        if (cp >= 0xD800 && cp <= 0xDFFF) {
            const std::uint32_t low = u + 1 < units ? unit(2 * (u + 1)) : 0;
            if (cp > 0xDBFF || low < 0xDC00 || low > 0xDFFF)
                throw inputError(sourceName, lineOf(out, out.size()), "invalid UTF-16 text (unpaired surrogate)");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
            ++u;
        }
        appendUtf8(out, cp);
    }
    if (body.size() % 2 != 0)
        throw inputError(sourceName, lineOf(out, out.size()), "invalid UTF-16 text (odd number of bytes)");
    return out;
}

constexpr bool isBinary(unsigned char c) {
    // Tab, line feed, vertical tab, form feed and carriage return are the only control characters text has.
    return (c < 0x20 && (c < '\t' || c > '\r')) || c == 0x7F;
}

// Whether any byte isBinary: a table lookup per byte OR-ed together, without a branch per byte.
bool anyBinary(std::string_view text) {
    static constexpr auto kTable = [] {
        std::array<unsigned char, 256> table{};
        for (unsigned c = 0; c < 256; ++c) table[c] = isBinary(static_cast<unsigned char>(c));
        return table;
    }();
    unsigned char any = 0;
    for (const char c : text) any |= kTable[static_cast<unsigned char>(c)];
    return any != 0;
}

} // namespace

void ObjLineLimit::add(std::string_view bytes, const std::string& sourceName) {
    if (!afterCarriageReturn_ && !std::memchr(bytes.data(), '\r', bytes.size())) {
        // Only "\n" ends lines here: one memchr per line.
        const char* p = bytes.data();
        const char* end = p + bytes.size();
        while (p < end) {
            const void* found = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
            const char* newline = found ? static_cast<const char*>(found) : end;
            length_ += static_cast<std::size_t>(newline - p);
            if (length_ > kMaxObjLineBytes) throw inputError(sourceName, line_, kObjLineTooLong);
            if (!found) return;
            ++line_;
            length_ = 0;
            p = newline + 1;
        }
        return;
    }
    std::size_t pos = 0;
    while (pos < bytes.size()) {
        const std::size_t end = findLineEnd(bytes, pos);
        const std::size_t run = (end == std::string_view::npos ? bytes.size() : end) - pos;
        if (run > 0) afterCarriageReturn_ = false;
        length_ += run;
        if (length_ > kMaxObjLineBytes) throw inputError(sourceName, line_, kObjLineTooLong);
        if (end == std::string_view::npos) return;
        // "\r\n" is one line end, even when the two arrive in different pieces.
        if (!(bytes[end] == '\n' && afterCarriageReturn_)) ++line_;
        afterCarriageReturn_ = bytes[end] == '\r';
        length_ = 0;
        pos = end + 1;
    }
}

std::string_view decodeObjText(std::string_view bytes, const std::string& sourceName, std::string& storage,
                               bool lineLengthsChecked) {
    std::string_view text = bytes;
    if (bytes.starts_with("\xEF\xBB\xBF")) {
        text.remove_prefix(3);
    } else if (bytes.starts_with("\xFE\xFF") || bytes.starts_with("\xFF\xFE")) {
        storage = transcodeUtf16(bytes.substr(2), bytes[0] == '\xFE', sourceName);
        text = storage;
    }

    const auto bad = !anyBinary(text) ? text.end() : std::find_if(text.begin(), text.end(), [](char c) {
        return isBinary(static_cast<unsigned char>(c));
    });
    if (bad != text.end()) {
        const auto offset = static_cast<std::size_t>(bad - text.begin());
        std::string problem = "binary data, not a text OBJ file";
        if (*bad == '\0' && text.data() == bytes.data() && text.size() >= 2 && (text[0] == '\0' || text[1] == '\0'))
            problem += " (UTF-16 text needs a byte-order mark)";
        throw inputError(sourceName, lineOf(text, offset), problem);
    }
    // Transcoded text has lines of other lengths than the bytes had.
    if (!lineLengthsChecked || text.data() != bytes.data() + (bytes.size() - text.size()))
        ObjLineLimit().add(text, sourceName);
    return text;
}

} // namespace vkmorph
