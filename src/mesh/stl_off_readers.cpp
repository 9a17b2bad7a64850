#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <unordered_map>

#include "core/error.h"
#include "mesh/mesh_readers.h"
#include "mesh/obj_numbers.h"
#include "mesh/text_lines.h"

namespace vkmorph {
namespace {

// --- STL ---------------------------------------------------------------------------------------------------------

struct PositionKey {
    double x, y, z;
    bool operator==(const PositionKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct PositionHash {
    std::size_t operator()(const PositionKey& k) const {
        auto bits = [](double d) {
            std::uint64_t b;
            d += 0.0; // -0 and +0 are one position
            std::memcpy(&b, &d, sizeof b);
            return b;
        };
        std::uint64_t h = bits(k.x) * 0x9E3779B97F4A7C15ull;
        h ^= bits(k.y) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
        h ^= bits(k.z) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
        return static_cast<std::size_t>(h);
    }
};

// Corners to vertices: one vertex for each position, in the order they first appear.
class Welder {
public:
    explicit Welder(PolygonSoup& soup) : soup_(soup) {}
    void corner(double x, double y, double z) {
        const PositionKey key{x + 0.0, y + 0.0, z + 0.0};
        auto [it, added] = index_.try_emplace(key, static_cast<std::uint32_t>(index_.size()));
        if (added) soup_.positions.insert(soup_.positions.end(), {x, y, z});
        soup_.corners.push_back(it->second);
    }
    void reserve(std::size_t corners) {
        index_.reserve(corners);
        soup_.corners.reserve(corners);
    }

private:
    PolygonSoup& soup_;
    std::unordered_map<PositionKey, std::uint32_t, PositionHash> index_;
};

constexpr std::size_t kStlHeaderBytes = 84, kStlFacetBytes = 50;

PolygonSoup readBinaryStl(std::string_view bytes, const std::string& source) {
    if (bytes.size() < kStlHeaderBytes)
        throw inputError(source, 0, "a binary STL file of " + std::to_string(bytes.size()) +
                                        " bytes: shorter than its 84-byte header");
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4); // little endian, as x86 and ARM are
    const std::uint64_t expected = kStlHeaderBytes + std::uint64_t{kStlFacetBytes} * count;
    if (expected != bytes.size())
        throw inputError(source, 0, "a binary STL file that declares " + std::to_string(count) + " triangles (" +
                                        std::to_string(expected) + " bytes) but has " + std::to_string(bytes.size()) +
                                        " bytes");
    PolygonSoup soup;
    Welder welder(soup);
    welder.reserve(3 * std::size_t{count});
    soup.faceSizes.assign(count, 3);
    for (std::size_t f = 0; f < count; ++f) {
        const std::size_t at = kStlHeaderBytes + f * kStlFacetBytes + 12; // after the facet normal
        float v[9];
        std::memcpy(v, bytes.data() + at, sizeof v);
        for (int k = 0; k < 9; ++k)
            if (!std::isfinite(v[k]))
                throw inputError(source, 0, "triangle " + std::to_string(f + 1) + " (at byte " +
                                                std::to_string(at + 4 * k) + "): a coordinate that is not finite");
        for (int c = 0; c < 3; ++c) welder.corner(v[3 * c], v[3 * c + 1], v[3 * c + 2]);
    }
    return soup;
}

PolygonSoup readAsciiStl(std::string_view text, const std::string& source) {
    TextLines lines(text);
    std::vector<std::string_view> t;
    PolygonSoup soup;
    Welder welder(soup);
    enum class State { Outside, Solid, Facet, Loop, EndLoop } state = State::Outside;
    int corners = 0;
    auto expect = [&](bool ok, const char* what) {
        if (!ok) throw inputError(source, lines.line(), std::string("expected ") + what);
    };
    while (lines.nextTokens(t)) {
        const std::string_view k = t[0];
        switch (state) {
        case State::Outside:
            expect(k == "solid", "'solid'");
            state = State::Solid;
            break;
        case State::Solid:
            if (k == "endsolid") {
                state = State::Outside;
                break;
            }
            expect(k == "facet" && t.size() == 5 && t[1] == "normal", "'facet normal NX NY NZ' or 'endsolid'");
            state = State::Facet;
            break;
        case State::Facet:
            expect(k == "outer" && t.size() == 2 && t[1] == "loop", "'outer loop'");
            state = State::Loop;
            corners = 0;
            break;
        case State::Loop:
            if (k == "endloop") {
                if (corners != 3)
                    throw inputError(source, lines.line(), "a facet of " + std::to_string(corners) +
                                                               " vertices: STL facets are triangles");
                state = State::EndLoop;
                break;
            }
            expect(k == "vertex" && t.size() == 4, "'vertex X Y Z' or 'endloop'");
            if (++corners > 3) throw inputError(source, lines.line(), "a facet of more than 3 vertices: STL facets are triangles");
            {
                double v[3];
                for (int c = 0; c < 3; ++c) {
                    const NumberStatus s = parseObjDouble(t[1 + c], v[c]);
                    if (s == NumberStatus::NotFinite)
                        throw inputError(source, lines.line(), "'" + std::string(t[1 + c]) + "' is not a finite number");
                    if (s != NumberStatus::Ok)
                        throw inputError(source, lines.line(), "'" + std::string(t[1 + c]) + "' is not a number");
                }
                welder.corner(v[0], v[1], v[2]);
            }
            break;
        case State::EndLoop:
            expect(k == "endfacet", "'endfacet'");
            soup.faceSizes.push_back(3);
            state = State::Solid;
            break;
        }
    }
    if (state != State::Outside) throw inputError(source, lines.line(), "the file ends inside a solid (no 'endsolid')");
    return soup;
}

// --- OFF ---------------------------------------------------------------------------------------------------------

double offNumber(std::string_view token, const std::string& source, std::size_t line) {
    double d = 0.0;
    const NumberStatus s = parseObjDouble(token, d);
    if (s == NumberStatus::NotFinite) throw inputError(source, line, "'" + std::string(token) + "' is not a finite number");
    if (s != NumberStatus::Ok) throw inputError(source, line, "'" + std::string(token) + "' is not a number");
    return d;
}

std::uint64_t offCount(std::string_view token, const std::string& source, std::size_t line) {
    std::int64_t i = 0;
    if (parseObjIndex(token, i) != NumberStatus::Ok || i < 0)
        throw inputError(source, line, "'" + std::string(token) + "' is not a count");
    return static_cast<std::uint64_t>(i);
}

bool isInteger(std::string_view token) { return token.find_first_of(".eE") == std::string_view::npos; }

} // namespace

PolygonSoup readStl(std::string_view bytes, const std::string& source) {
    // "solid" starts ASCII files, and some binary headers too: a binary file has exactly the size its count says.
    if (bytes.size() >= kStlHeaderBytes) {
        std::uint32_t count = 0;
        std::memcpy(&count, bytes.data() + 80, 4);
        if (kStlHeaderBytes + std::uint64_t{kStlFacetBytes} * count == bytes.size()) return readBinaryStl(bytes, source);
    }
    const std::size_t first = bytes.find_first_not_of(" \t\r\n");
    if (first != std::string_view::npos && bytes.substr(first, 5) == "solid") return readAsciiStl(bytes, source);
    return readBinaryStl(bytes, source);
}

PolygonSoup readOff(std::string_view text, const std::string& source) {
    TextLines lines(text);
    std::vector<std::string_view> t;
    if (!lines.nextTokens(t, '#')) throw inputError(source, 0, "no vertices: the file is empty");
    std::string_view key = t[0];
    const std::size_t headerLine = lines.line();
    if (key == "OFF" && t.size() > 1 && t[1] == "BINARY")
        throw inputError(source, headerLine, "binary OFF is not read (only ASCII OFF)");
    bool colors = false, normals = false;
    if (key.starts_with("C")) colors = true, key.remove_prefix(1);
    if (key.starts_with("N")) normals = true, key.remove_prefix(1);
    if (key != "OFF")
        throw inputError(source, headerLine, "not an OFF file: the first line is not OFF, COFF, NOFF or CNOFF");
    if (t.size() > 1) {
        t.erase(t.begin()); // the counts on the header line
    } else if (!lines.nextTokens(t, '#')) {
        throw inputError(source, headerLine, "the file ends before its counts");
    }
    if (t.size() < 2 || t.size() > 3) throw inputError(source, lines.line(), "expected the counts 'VERTICES FACES [EDGES]'");
    const std::uint64_t vertexCount = offCount(t[0], source, lines.line());
    const std::uint64_t faceCount = offCount(t[1], source, lines.line());
    // Each vertex and face takes a line of at least a few characters: counts beyond that are not in the file.
    const std::size_t rest = text.size() - std::min(text.size(), lines.offset());
    if (vertexCount > rest / 6 || faceCount > rest / 6 || vertexCount > std::numeric_limits<std::uint32_t>::max())
        throw inputError(source, lines.line(), "declares " + std::to_string(vertexCount) + " vertices and " +
                                                   std::to_string(faceCount) +
                                                   " faces, more than the rest of the file can hold");
    PolygonSoup soup;
    soup.positions.resize(3 * vertexCount);
    if (normals) soup.normals.resize(vertexCount);
    if (colors) soup.colors.resize(vertexCount);
    const std::size_t least = 3 + (normals ? 3 : 0) + (colors ? 3 : 0);
    for (std::size_t i = 0; i < vertexCount; ++i) {
        if (!lines.nextTokens(t, '#')) throw inputError(source, lines.line(), "the file ends before its last vertex");
        if (t.size() < least) throw inputError(source, lines.line(), "expected " + std::to_string(least) + " numbers for a vertex");
        for (int c = 0; c < 3; ++c) soup.positions[3 * i + c] = offNumber(t[c], source, lines.line());
        std::size_t k = 3;
        if (normals) {
            for (int c = 0; c < 3; ++c) soup.normals[i][c] = static_cast<float>(offNumber(t[k + c], source, lines.line()));
            k += 3;
        }
        if (colors)
            for (int c = 0; c < 3; ++c) {
                const double v = offNumber(t[k + c], source, lines.line());
                soup.colors[i][c] = static_cast<float>(isInteger(t[k + c]) ? v / 255.0 : v);
            }
    }
    soup.faceSizes.reserve(faceCount);
    for (std::size_t f = 0; f < faceCount; ++f) {
        if (!lines.nextTokens(t, '#')) throw inputError(source, lines.line(), "the file ends before its last face");
        const std::uint64_t n = offCount(t[0], source, lines.line());
        if (n < 3) throw inputError(source, lines.line(), "a face of fewer than 3 vertices");
        if (t.size() < n + 1) throw inputError(source, lines.line(), "a face of " + std::to_string(n) + " vertices with fewer indices");
        for (std::size_t c = 1; c <= n; ++c) {
            const std::uint64_t index = offCount(t[c], source, lines.line());
            if (index >= vertexCount)
                throw inputError(source, lines.line(), "vertex index " + std::to_string(index) + " is out of range (" +
                                                           std::to_string(vertexCount) + " vertices)");
            soup.corners.push_back(static_cast<std::uint32_t>(index));
        }
        soup.faceSizes.push_back(static_cast<std::uint32_t>(n)); // colours after the indices are not used
    }
    return soup;
}

} // namespace vkmorph
