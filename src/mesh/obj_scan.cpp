#include "mesh/obj_scan.h"

#include <algorithm>
#include <charconv>

#include "core/error.h"
#include "mesh/text_lines.h"
#include "mesh/obj_numbers.h"

namespace vkmorph {
namespace {

bool isComment(std::string_view line) {
    const std::size_t first = line.find_first_not_of(" \t");
    return first != std::string_view::npos && line[first] == '#';
}

// Calls f(line, number) for each logical line: "\n", "\r\n" and a lone "\r" end a line (as for tinyobjloader),
// and a line ending in `\` goes on in the next one unless it is a comment; `number` is where the logical line
// starts. Returns whether a line was continued.
template <class F>
bool forEachLine(std::string_view text, F&& f) {
    std::string joined;
    bool joining = false, anyJoined = false;
    std::size_t number = 0, joinedNumber = 0, pos = 0;
    while (pos < text.size()) {
        std::size_t end = findLineEnd(text, pos);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(pos, end - pos);
        ++number;
        pos = end + (text.substr(end, 2) == "\r\n" ? 2 : 1);

        // A comment ending in a backslash (a Windows path, say) does not swallow the next line.
        if (line.ends_with('\\') && (joining || !isComment(line))) {
            if (!joining) joinedNumber = number;
            joining = anyJoined = true;
            joined.append(line.substr(0, line.size() - 1)).push_back(' ');
            continue;
        }
        if (joining) {
            joined.append(line);
            f(std::string_view(joined), joinedNumber);
            joined.clear();
            joining = false;
        } else {
            f(line, number);
        }
    }
    if (joining) f(std::string_view(joined), joinedNumber); // the file ends in a backslash
    return anyJoined;
}

bool isBlank(char c) { return c == ' ' || c == '\t'; }

// Removes and returns the next space- or tab-separated token; empty at the end of the line.
std::string_view nextToken(std::string_view& line) {
    std::size_t b = 0;
    while (b < line.size() && isBlank(line[b])) ++b;
    std::size_t e = b;
    while (e < line.size() && !isBlank(line[e])) ++e;
    const std::string_view token = line.substr(b, e - b);
    line.remove_prefix(e);
    return token;
}

enum class Keyword { Other, Position, Texcoord, Normal, Face, Line, Point };

Keyword keywordOf(std::string_view word) {
    if (word == "v") return Keyword::Position;
    if (word == "vt") return Keyword::Texcoord;
    if (word == "vn") return Keyword::Normal;
    if (word == "f") return Keyword::Face;
    if (word == "l") return Keyword::Line;
    if (word == "p") return Keyword::Point;
    return Keyword::Other;
}

// tinyobjloader computes a number as its digits' value times 5^e times 2^e, in doubles: a zero with an exponent
// past about 440 (`0e500`) comes out NaN and a mantissa of over 300 digits infinite, where the number is 0 or an
// ordinary float. Such a token (an exponent of three digits or more, or a token of over 300 characters: a
// generous margin, since rewriting a number it would have read right changes nothing) is rewritten in the text
// tinyobjloader reads, as the double it is.
bool misreadByTinyobj(std::string_view token) {
    if (token.size() > 300) return true;
    const std::size_t e = token.find_first_of("eE");
    if (e == std::string_view::npos) return false;
    std::string_view exponent = token.substr(e + 1);
    if (!exponent.empty() && (exponent[0] == '+' || exponent[0] == '-')) exponent.remove_prefix(1);
    const std::size_t first = exponent.find_first_not_of('0');
    return first != std::string_view::npos && exponent.size() - first > 2;
}

// The `v`, `vt` or `vn` line (its keyword and numbers, already checked) with each token tinyobjloader would misread
// written as the double it is.
std::string rewriteMisreadNumbers(std::string_view keyword, std::string_view numbers) {
    std::string line(keyword);
    for (std::string_view token = nextToken(numbers); !token.empty(); token = nextToken(numbers)) {
        line.push_back(' ');
        if (!misreadByTinyobj(token)) {
            line.append(token);
            continue;
        }
        double value = 0.0;
        parseObjDouble(token, value);
        char text[32];
        const auto written = std::to_chars(text, text + sizeof text, value);
        line.append(text, written.ptr);
    }
    return line;
}

std::string count(std::size_t n, const char* one, const char* many) {
    if (n == 0) return std::string("no ") + many;
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

struct Counts {
    std::size_t positions = 0, texcoords = 0, normals = 0;
};

// One kind of index within an element: a vertex, texture coordinate or normal index.
struct IndexKind {
    const char* name;  // "index", "texture coordinate index", "normal index"
    const char* one;   // what it counts
    const char* many;
    std::size_t Counts::*counter;
};
constexpr IndexKind kVertexIndex{"index", "vertex", "vertices", &Counts::positions};
constexpr IndexKind kTexcoordIndex{"texture coordinate index", "texture coordinate", "texture coordinates",
                                   &Counts::texcoords};
constexpr IndexKind kNormalIndex{"normal index", "normal", "normals", &Counts::normals};

std::string declaredBefore(std::size_t n, const IndexKind& kind) {
    if (n == 0) return std::string("no ") + kind.many + " are declared before this line";
    return "only " + count(n, kind.one, kind.many) + (n == 1 ? " is" : " are") + " declared before this line";
}

struct CornerTokens {
    std::string_view v, vt, vn;
};

// v, v/vt, v//vn or v/vt/vn; false for anything else (`1/`, `1//`, `/2`, `1/2/3/4`).
bool splitCorner(std::string_view token, CornerTokens& c) {
    const std::size_t s1 = token.find('/');
    c.v = token.substr(0, s1);
    if (c.v.empty()) return false;
    if (s1 == std::string_view::npos) return true;
    const std::size_t s2 = token.find('/', s1 + 1);
    if (s2 == std::string_view::npos) {
        c.vt = token.substr(s1 + 1);
        return !c.vt.empty();
    }
    c.vt = token.substr(s1 + 1, s2 - s1 - 1);
    c.vn = token.substr(s2 + 1);
    return !c.vn.empty() && c.vn.find('/') == std::string_view::npos;
}

class Scanner {
public:
    Scanner(const std::string& source, const Counts& totals, ObjScan& scan)
        : source_(source), totals_(totals), scan_(scan) {}

    void line(std::string_view text, std::size_t number) {
        number_ = number;
        std::string_view rest = text;
        const Keyword keyword = keywordOf(nextToken(rest));
        if (keyword == Keyword::Other) return;
        if (const auto hash = rest.find('#'); hash != std::string_view::npos) {
            rest = rest.substr(0, hash);
            scan_.needsCleanText = true;
        }
        switch (keyword) {
        case Keyword::Position: position(rest); break;
        case Keyword::Texcoord: numbers(rest, "a `vt` line", 1, "texture coordinate"); ++sofar_.texcoords; break;
        case Keyword::Normal: numbers(rest, "a `vn` line", 3, "normal coordinate"); ++sofar_.normals; break;
        case Keyword::Face: element(rest, "face", 3); break;
        case Keyword::Line: element(rest, "line", 2); break;
        case Keyword::Point: element(rest, "point", 1); break;
        case Keyword::Other: break;
        }
    }

private:
    [[noreturn]] void fail(const std::string& problem) const { throw inputError(source_, number_, problem); }

    std::size_t numbers(std::string_view rest, const char* what, std::size_t least, const char* component) {
        std::size_t n = 0;
        for (std::string_view token = nextToken(rest); !token.empty(); token = nextToken(rest), ++n) {
            float value = 0.0f;
            const NumberStatus status = parseObjFloat(token, value);
            if (status == NumberStatus::Invalid)
                fail(std::string(component) + " '" + std::string(token) + "' is not a valid number");
            if (status == NumberStatus::NotFinite)
                fail(std::string(component) + " '" + std::string(token) + "' is not a finite number");
            if (misreadByTinyobj(token)) scan_.needsCleanText = true;
        }
        if (n < least)
            fail(std::string(what) + " needs at least " + std::to_string(least) + " coordinate" +
                 (least == 1 ? "" : "s") + ", this one has " + std::to_string(n));
        return n;
    }

    void position(std::string_view rest) {
        std::string_view coordinates = rest;
        if (numbers(rest, "a `v` line", 3, "coordinate") >= 6) ++scan_.coloredPositions;
        for (int k = 0; k < 3; ++k) {
            double value = 0.0;
            parseObjDouble(nextToken(coordinates), value); // checked by numbers() above
            scan_.positions.push_back(value);
        }
        ++sofar_.positions;
    }

    // The 0-based index `token` names, checked against what the file declares.
    std::uint32_t resolve(std::string_view token, const char* element, const IndexKind& kind) const {
        auto what = [&] { return std::string(element) + " " + kind.name + " "; }; // only for the message
        std::int64_t value = 0;
        if (parseObjIndex(token, value) != NumberStatus::Ok)
            fail(what() + "'" + std::string(token) + "' is not a whole number");
        if (value == 0) fail(what() + "0 is invalid: OBJ indices start at 1");
        const std::size_t total = totals_.*kind.counter, sofar = sofar_.*kind.counter;
        if (value > 0) {
            if (static_cast<std::uint64_t>(value) > total)
                fail(what() + std::string(token) + " is out of range (the file has " +
                     count(total, kind.one, kind.many) + ")");
            return static_cast<std::uint32_t>(value - 1);
        }
        // Relative: -1 is the last one declared so far.
        if (static_cast<std::uint64_t>(-(value + 1)) >= sofar)
            fail(what() + std::string(token) + " is out of range (" + declaredBefore(sofar, kind) + ")");
        return static_cast<std::uint32_t>(static_cast<std::int64_t>(sofar) + value);
    }

    // `f`, `l` and `p`: v, v/vt, v//vn or v/vt/vn for each vertex.
    void element(std::string_view rest, const char* name, std::size_t least) {
        const bool isLine = name[0] == 'l', isPoint = name[0] == 'p';
        std::uint32_t n = 0;
        for (std::string_view token = nextToken(rest); !token.empty(); token = nextToken(rest), ++n) {
            CornerTokens corner;
            if (!splitCorner(token, corner))
                fail(std::string(name) + " vertex '" + std::string(token) +
                     "' is malformed (expected v, v/vt, v//vn or v/vt/vn)");
            const std::uint32_t vertex = resolve(corner.v, name, kVertexIndex);
            if (!corner.vt.empty()) resolve(corner.vt, name, kTexcoordIndex);
            if (!corner.vn.empty()) resolve(corner.vn, name, kNormalIndex);
            if (isLine) scan_.lineVertices.push_back(vertex);
            if (isPoint) scan_.pointVertices.push_back(vertex);
        }
        if (n < least)
            fail(std::string("a ") + name + " needs at least " + count(least, "vertex", "vertices") +
                 ", this one has " + std::to_string(n));
        if (isLine) scan_.lineSizes.push_back(n);
        else if (!isPoint) scan_.faceSizes.push_back(n);
    }

    const std::string& source_;
    const Counts& totals_;
    Counts sofar_;
    ObjScan& scan_;
    std::size_t number_ = 0;
};

} // namespace

ObjScan scanObj(std::string_view text, const std::string& sourceName) {
    // Positive indices may point forward, so the totals come first.
    Counts totals;
    forEachLine(text, [&](std::string_view line, std::size_t) {
        switch (keywordOf(nextToken(line))) {
        case Keyword::Position: ++totals.positions; break;
        case Keyword::Texcoord: ++totals.texcoords; break;
        case Keyword::Normal: ++totals.normals; break;
        default: break;
        }
    });

    ObjScan scan;
    scan.positions.reserve(3 * totals.positions);
    Scanner scanner(sourceName, totals, scan);
    if (forEachLine(text, [&](std::string_view line, std::size_t number) { scanner.line(line, number); }))
        scan.needsCleanText = true;

    if (totals.positions == 0)
        throw inputError(sourceName, 0, text.find_first_not_of(" \t\r\n") == std::string_view::npos
                                            ? "no vertices: the file is empty"
                                            : "no vertices: the file has no `v` lines");
    scan.positionCount = totals.positions;
    scan.texcoordCount = totals.texcoords;
    scan.normalCount = totals.normals;
    return scan;
}

std::string cleanObjText(std::string_view text) {
    std::string clean;
    clean.reserve(text.size());
    forEachLine(text, [&](std::string_view line, std::size_t) {
        std::string_view rest = line;
        const std::string_view word = nextToken(rest);
        const Keyword keyword = keywordOf(word);
        if (keyword != Keyword::Other) line = line.substr(0, line.find('#'));
        if (keyword == Keyword::Position || keyword == Keyword::Texcoord || keyword == Keyword::Normal) {
            rest = line.substr(std::min(line.size(), static_cast<std::size_t>(rest.data() - line.data())));
            std::string_view tokens = rest;
            bool misread = false;
            for (std::string_view token = nextToken(tokens); !token.empty(); token = nextToken(tokens))
                misread = misread || misreadByTinyobj(token);
            if (misread) {
                clean.append(rewriteMisreadNumbers(word, rest)).push_back('\n');
                return;
            }
        }
        clean.append(line).push_back('\n');
    });
    return clean;
}

} // namespace vkmorph
