#include "mesh/obj_fast.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <thread>
#include <vector>

namespace vkmorph {
namespace {

// Up to this magnitude a double rounds to a finite float, as the checking pass requires; past it the careful path
// decides. Smaller numbers than a float holds become 0 (or a subnormal float), as they do there.
constexpr double kFastLargest = 3.0e38;
constexpr unsigned kFastMostThreads = 8;

struct FastGiveUp {}; // thrown within a chunk, caught by its thread

bool fastBlank(char c) { return c == ' ' || c == '\t'; }

// What one piece of the text holds. Indices are resolved as they are read: positive ones need no context (they
// are checked against the file's totals once every piece is read), negative ones count back from the elements
// declared so far, which only the first piece knows.
class FastChunk {
public:
    explicit FastChunk(bool first) : first_(first) {}

    void read(const char* p, const char* end) {
        while (p < end) {
            const char* newline = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
            const char* lineEnd = newline ? newline : end;
            const char* e = lineEnd;
            if (e > p && e[-1] == '\r') --e;
            line(p, e);
            p = newline ? newline + 1 : end;
        }
    }

    ObjElements out;
    std::string materialLines;
    std::size_t positions = 0, texcoords = 0, normals = 0, colored = 0;
    std::uint64_t largestPosition = 0, largestTexcoord = 0, largestNormal = 0; // 1-based positive indices
    bool anyNormal = false, anyTexcoord = false;
    bool relative = false; // a negative index outside the first piece: the text must be read as one
    bool gaveUp = false;
    std::exception_ptr failure; // out of memory, say

private:
    [[noreturn]] static void giveUp() { throw FastGiveUp{}; }

    void line(const char* p, const char* e) {
        while (p < e && fastBlank(*p)) ++p;
        if (p == e) return;
        auto keywordEnds = [e](const char* k) { return k == e || fastBlank(*k); };
        const char c = *p;
        if (c == 'v') {
            if (keywordEnds(p + 1)) return position(p + 1, e);
            if (p + 1 < e && p[1] == 't' && keywordEnds(p + 2)) return texcoord(p + 2, e);
            if (p + 1 < e && p[1] == 'n' && keywordEnds(p + 2)) return normal(p + 2, e);
        } else if ((c == 'f' || c == 'l' || c == 'p') && keywordEnds(p + 1)) {
            return element(c, p + 1, e);
        }
        other(p, e);
    }

    // A line the geometry does not use: a lone carriage return in it would end it early, and a backslash at the
    // end of one that is not a comment would join the next line to it; both are left to the careful path.
    void other(const char* p, const char* e) {
        if (std::memchr(p, '\r', static_cast<std::size_t>(e - p))) giveUp();
        if (*p != '#' && e[-1] == '\\') giveUp();
        if (e - p > 6 && std::memcmp(p, "mtllib", 6) == 0 && fastBlank(p[6])) {
            materialLines.append(p, e);
            materialLines.push_back('\n');
        }
    }

    // The next space- or tab-separated token, false at the end of the line.
    static bool token(const char*& p, const char* e, const char*& first, const char*& last) {
        while (p < e && fastBlank(*p)) ++p;
        if (p == e) return false;
        first = p;
        while (p < e && !fastBlank(*p)) ++p;
        last = p;
        return true;
    }

    // The checking pass's number syntax (obj_numbers.h): std::from_chars after an optional `+`.
    static double number(const char* first, const char* last) {
        if (*first == '+') {
            ++first;
            if (first == last || *first == '+' || *first == '-') giveUp();
        }
        double d = 0.0;
        const auto [end, ec] = std::from_chars(first, last, d, std::chars_format::general);
        if (ec != std::errc() || end != last) giveUp();
        const double magnitude = std::fabs(d);
        if (!(magnitude <= kFastLargest)) giveUp();
        return d;
    }

    // The numbers of a `v`, `vt` or `vn` line, the first N of them into `values` (the rest only checked);
    // returns how many there were.
    template <std::size_t N>
    static std::size_t numbers(const char* p, const char* e, double (&values)[N]) {
        std::size_t n = 0;
        const char *first = nullptr, *last = nullptr;
        while (token(p, e, first, last)) {
            const double d = number(first, last);
            if (n < N) values[n] = d;
            ++n;
        }
        return n;
    }

    void position(const char* p, const char* e) {
        double v[6] = {};
        const std::size_t n = numbers(p, e, v);
        if (n < 3) giveUp();
        out.positions.insert(out.positions.end(), v, v + 3);
        // Colours only while every `v` line so far has them: they are used only when all have.
        if (n >= 6 && colored == positions) {
            ++colored;
            for (int k = 3; k < 6; ++k) out.colors.push_back(static_cast<float>(v[k]));
        }
        ++positions;
    }

    void texcoord(const char* p, const char* e) {
        double v[2] = {};
        if (numbers(p, e, v) < 1) giveUp();
        out.texcoords.push_back(static_cast<float>(v[0]));
        out.texcoords.push_back(static_cast<float>(v[1])); // 0 when the line has only u
        ++texcoords;
    }

    void normal(const char* p, const char* e) {
        double v[3] = {};
        if (numbers(p, e, v) < 3) giveUp();
        for (double d : v) out.normals.push_back(static_cast<float>(d));
        ++normals;
    }

    // A 1-based OBJ index, `-` for relative, up to the end of the token or a `/`; 0-based on return.
    std::uint32_t index(const char*& q, const char* last, std::size_t sofar, std::uint64_t& largest) {
        const bool negative = q < last && *q == '-';
        if (negative) ++q;
        const char* digits = q;
        std::uint64_t value = 0;
        while (q < last && static_cast<unsigned>(*q - '0') < 10) {
            value = value * 10 + static_cast<unsigned>(*q - '0');
            if (++q - digits > 10) giveUp();
        }
        if (q == digits || value == 0 || value > 0x7FFFFFFF) giveUp();
        if (!negative) {
            largest = std::max(largest, value);
            return static_cast<std::uint32_t>(value - 1);
        }
        if (!first_) {
            relative = true;
            giveUp();
        }
        if (value > sofar) giveUp();
        return static_cast<std::uint32_t>(sofar - value);
    }

    // `f`, `l` and `p`: v, v/vt, v//vn or v/vt/vn for each vertex.
    void element(char kind, const char* p, const char* e) {
        std::uint32_t n = 0;
        const char *first = nullptr, *last = nullptr;
        while (token(p, e, first, last)) {
            const char* q = first;
            const std::uint32_t v = index(q, last, positions, largestPosition);
            std::int32_t vt = -1, vn = -1;
            if (q < last) {
                if (*q++ != '/') giveUp();
                if (q < last && *q == '/') {
                    ++q;
                    vn = static_cast<std::int32_t>(index(q, last, normals, largestNormal));
                } else {
                    vt = static_cast<std::int32_t>(index(q, last, texcoords, largestTexcoord));
                    if (q < last) {
                        if (*q++ != '/') giveUp();
                        vn = static_cast<std::int32_t>(index(q, last, normals, largestNormal));
                    }
                }
                if (q != last) giveUp();
            }
            ++n;
            if (kind == 'f') {
                out.corners.push_back(v);
                out.cornerNormals.push_back(vn);
                out.cornerTexcoords.push_back(vt);
                anyNormal |= vn >= 0;
                anyTexcoord |= vt >= 0;
            } else if (kind == 'l') {
                out.lineVertices.push_back(v);
            } else {
                out.pointVertices.push_back(v);
            }
        }
        const std::uint32_t least = kind == 'f' ? 3 : kind == 'l' ? 2 : 1;
        if (n < least) giveUp();
        if (kind == 'f') out.faceSizes.push_back(n);
        if (kind == 'l') out.lineSizes.push_back(n);
    }

    bool first_;
};

template <class T>
void appendAll(std::vector<T>& to, std::vector<T>& from) {
    if (to.empty()) {
        to.swap(from);
        return;
    }
    to.insert(to.end(), from.begin(), from.end());
    std::vector<T>().swap(from);
}

// The text cut into `count` pieces at line ends, read one thread each; nothing when a piece gave up.
std::optional<ObjFastResult> readPieces(std::string_view text, std::size_t count, bool& relative) {
    std::vector<std::size_t> cuts{0};
    for (std::size_t i = 1; i < count; ++i) {
        const std::size_t newline = text.find('\n', std::max(cuts.back(), text.size() / count * i));
        cuts.push_back(newline == std::string_view::npos ? text.size() : newline + 1);
    }
    cuts.push_back(text.size());

    std::vector<FastChunk> chunks;
    chunks.reserve(count);
    for (std::size_t i = 0; i < count; ++i) chunks.emplace_back(i == 0);
    auto run = [&](std::size_t i) {
        FastChunk& chunk = chunks[i];
        try {
            chunk.read(text.data() + cuts[i], text.data() + cuts[i + 1]);
        } catch (const FastGiveUp&) {
            chunk.gaveUp = true;
        } catch (...) {
            chunk.failure = std::current_exception();
        }
    };
    std::vector<std::thread> pool;
    for (std::size_t i = 1; i < count; ++i) pool.emplace_back(run, i);
    run(0);
    for (std::thread& thread : pool) thread.join();

    for (FastChunk& chunk : chunks)
        if (chunk.failure) std::rethrow_exception(chunk.failure);
    relative = std::any_of(chunks.begin(), chunks.end(), [](const FastChunk& c) { return c.relative; });
    if (std::any_of(chunks.begin(), chunks.end(), [](const FastChunk& c) { return c.gaveUp; })) return std::nullopt;

    std::size_t positions = 0, texcoords = 0, normals = 0, colored = 0;
    std::uint64_t largestPosition = 0, largestTexcoord = 0, largestNormal = 0;
    bool anyNormal = false, anyTexcoord = false;
    for (const FastChunk& c : chunks) {
        positions += c.positions;
        texcoords += c.texcoords;
        normals += c.normals;
        colored += c.colored;
        largestPosition = std::max(largestPosition, c.largestPosition);
        largestTexcoord = std::max(largestTexcoord, c.largestTexcoord);
        largestNormal = std::max(largestNormal, c.largestNormal);
        anyNormal |= c.anyNormal;
        anyTexcoord |= c.anyTexcoord;
    }
    // No vertices, or an index past the end: the careful path says which line.
    if (positions == 0 || largestPosition > positions || largestTexcoord > texcoords || largestNormal > normals)
        return std::nullopt;

    ObjFastResult result;
    ObjElements& e = result.elements;
    for (FastChunk& c : chunks) {
        appendAll(e.positions, c.out.positions);
        appendAll(e.colors, c.out.colors);
        appendAll(e.normals, c.out.normals);
        appendAll(e.texcoords, c.out.texcoords);
        appendAll(e.faceSizes, c.out.faceSizes);
        appendAll(e.corners, c.out.corners);
        appendAll(e.cornerNormals, c.out.cornerNormals);
        appendAll(e.cornerTexcoords, c.out.cornerTexcoords);
        appendAll(e.lineSizes, c.out.lineSizes);
        appendAll(e.lineVertices, c.out.lineVertices);
        appendAll(e.pointVertices, c.out.pointVertices);
        result.materialLines += c.materialLines;
    }
    if (colored != positions) e.colors.clear();
    if (!anyNormal) e.cornerNormals.clear();
    if (!anyTexcoord) e.cornerTexcoords.clear();
    return result;
}

} // namespace

std::optional<ObjFastResult> readObjFast(std::string_view text, unsigned threads, std::size_t pieceBytes) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t count = std::clamp<std::size_t>(text.size() / std::max<std::size_t>(pieceBytes, 1), 1,
                                                      std::min(threads, kFastMostThreads));
    bool relative = false;
    std::optional<ObjFastResult> result = readPieces(text, count, relative);
    // Relative indices past the first piece count from elements another piece holds: read it again as one.
    if (!result && relative && count > 1) result = readPieces(text, 1, relative);
    return result;
}

} // namespace vkmorph
