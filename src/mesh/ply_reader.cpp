#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>

#include "core/error.h"
#include "mesh/mesh_readers.h"
#include "mesh/obj_numbers.h"
#include "mesh/text_lines.h"

namespace vkmorph {
namespace {

enum class PlyEncoding { Ascii, LittleEndian, BigEndian };
enum class PlyType { Int8, Uint8, Int16, Uint16, Int32, Uint32, Float32, Float64 };

std::optional<PlyType> plyType(std::string_view name) {
    if (name == "char" || name == "int8") return PlyType::Int8;
    if (name == "uchar" || name == "uint8") return PlyType::Uint8;
    if (name == "short" || name == "int16") return PlyType::Int16;
    if (name == "ushort" || name == "uint16") return PlyType::Uint16;
    if (name == "int" || name == "int32") return PlyType::Int32;
    if (name == "uint" || name == "uint32") return PlyType::Uint32;
    if (name == "float" || name == "float32") return PlyType::Float32;
    if (name == "double" || name == "float64") return PlyType::Float64;
    return std::nullopt;
}

std::size_t plySize(PlyType t) {
    switch (t) {
    case PlyType::Int8:
    case PlyType::Uint8: return 1;
    case PlyType::Int16:
    case PlyType::Uint16: return 2;
    case PlyType::Int32:
    case PlyType::Uint32:
    case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
    }
    return 1;
}

bool isFloatType(PlyType t) { return t == PlyType::Float32 || t == PlyType::Float64; }

// What a property of the vertex element is to vkmorph.
enum class VertexRole { None, X, Y, Z, Nx, Ny, Nz, Red, Green, Blue, U, V };

VertexRole vertexRole(std::string_view name) {
    static constexpr std::pair<std::string_view, VertexRole> kRoles[] = {
        {"x", VertexRole::X},          {"y", VertexRole::Y},           {"z", VertexRole::Z},
        {"nx", VertexRole::Nx},        {"ny", VertexRole::Ny},         {"nz", VertexRole::Nz},
        {"red", VertexRole::Red},      {"green", VertexRole::Green},   {"blue", VertexRole::Blue},
        {"r", VertexRole::Red},        {"g", VertexRole::Green},       {"b", VertexRole::Blue},
        {"diffuse_red", VertexRole::Red}, {"diffuse_green", VertexRole::Green}, {"diffuse_blue", VertexRole::Blue},
        {"s", VertexRole::U},          {"t", VertexRole::V},           {"u", VertexRole::U},
        {"v", VertexRole::V},          {"texture_u", VertexRole::U},   {"texture_v", VertexRole::V},
        {"texture_s", VertexRole::U},  {"texture_t", VertexRole::V},
    };
    for (const auto& [n, role] : kRoles)
        if (n == name) return role;
    return VertexRole::None;
}

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::Float32;
    bool list = false;
    PlyType countType = PlyType::Uint8;
};

struct PlyElement {
    std::string name;
    std::uint64_t count = 0;
    std::vector<PlyProperty> properties;
    std::size_t line = 0; // of its `element` line
};

struct PlyHeader {
    PlyEncoding encoding = PlyEncoding::Ascii;
    std::vector<PlyElement> elements;
    std::size_t bodyOffset = 0; // first byte after end_header's line
    std::size_t bodyLine = 0;   // the line the body starts on (ASCII)
};

// A PLY header is short; one this long is not a PLY header.
constexpr std::size_t kMaxPlyHeaderBytes = std::size_t{1} << 20;
// The largest count of vertices or faces (indices are 32-bit).
constexpr std::uint64_t kMaxPlyCount = std::numeric_limits<std::uint32_t>::max();

PlyHeader readHeader(std::string_view bytes, const std::string& source) {
    TextLines lines(bytes.substr(0, std::min(bytes.size(), kMaxPlyHeaderBytes)));
    std::string_view text;
    std::vector<std::string_view> t;
    if (!lines.next(text) || text != "ply") throw inputError(source, 1, "not a PLY file: it does not start with 'ply'");
    PlyHeader header;
    bool format = false;
    while (true) {
        if (!lines.next(text)) throw inputError(source, 0, "the PLY header has no end_header line");
        TextLines::split(text, t);
        const std::size_t line = lines.line();
        if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
        if (t[0] == "format") {
            if (t.size() != 3 || t[2] != "1.0") throw inputError(source, line, "expected 'format ENCODING 1.0'");
            if (t[1] == "ascii") header.encoding = PlyEncoding::Ascii;
            else if (t[1] == "binary_little_endian") header.encoding = PlyEncoding::LittleEndian;
            else if (t[1] == "binary_big_endian") header.encoding = PlyEncoding::BigEndian;
            else throw inputError(source, line, "unknown PLY format '" + std::string(t[1]) + "'");
            format = true;
        } else if (t[0] == "element") {
            std::int64_t count = 0;
            if (t.size() != 3 || parseObjIndex(t[2], count) != NumberStatus::Ok || count < 0)
                throw inputError(source, line, "expected 'element NAME COUNT'");
            if (static_cast<std::uint64_t>(count) > kMaxPlyCount)
                throw inputError(source, line, "element '" + std::string(t[1]) + "' has more than 2^32 - 1 entries");
            header.elements.push_back({std::string(t[1]), static_cast<std::uint64_t>(count), {}, line});
        } else if (t[0] == "property") {
            if (header.elements.empty()) throw inputError(source, line, "a property before any element");
            PlyProperty p;
            if (t.size() == 5 && t[1] == "list") {
                const auto countType = plyType(t[2]), type = plyType(t[3]);
                if (!countType || !type || isFloatType(*countType))
                    throw inputError(source, line, "expected 'property list COUNT-TYPE TYPE NAME' of integer count");
                p = {std::string(t[4]), *type, true, *countType};
            } else if (t.size() == 3) {
                const auto type = plyType(t[1]);
                if (!type) throw inputError(source, line, "unknown property type '" + std::string(t[1]) + "'");
                p = {std::string(t[2]), *type, false, PlyType::Uint8};
            } else {
                throw inputError(source, line, "expected 'property TYPE NAME' or 'property list COUNT-TYPE TYPE NAME'");
            }
            header.elements.back().properties.push_back(p);
        } else if (t[0] == "end_header") {
            if (!format) throw inputError(source, line, "the PLY header has no format line");
            header.bodyOffset = lines.offset();
            header.bodyLine = line + 1;
            return header;
        } else {
            throw inputError(source, line, "unknown PLY header line '" + std::string(t[0]) + "'");
        }
    }
}

// Values of the body, one after another, ASCII or binary.
class PlyValues {
public:
    PlyValues(std::string_view bytes, const PlyHeader& header, const std::string& source)
        : bytes_(bytes), pos_(header.bodyOffset), encoding_(header.encoding), source_(source),
          lines_(bytes, header.bodyOffset) {
        line_ = header.bodyLine - 1;
    }

    // Starts the next element entry: an ASCII entry is one line.
    void beginEntry() {
        if (encoding_ != PlyEncoding::Ascii) return;
        std::string_view text;
        do {
            if (!lines_.next(text)) throw inputError(source_, 0, "the file ends before its last element");
            ++line_;
            TextLines::split(text, tokens_);
        } while (tokens_.empty());
        token_ = 0;
    }
    void endEntry() {
        if (encoding_ == PlyEncoding::Ascii && token_ != tokens_.size())
            throw error("more values on the line than the element's properties");
    }

    double number(PlyType type) {
        if (encoding_ == PlyEncoding::Ascii) {
            if (token_ >= tokens_.size()) throw error("fewer values on the line than the element's properties");
            const std::string_view token = tokens_[token_++];
            if (isFloatType(type)) {
                double d = 0.0;
                const NumberStatus s = parseObjDouble(token, d);
                if (s == NumberStatus::NotFinite) throw error("'" + std::string(token) + "' is not a finite number");
                if (s != NumberStatus::Ok) throw error("'" + std::string(token) + "' is not a number");
                return d;
            }
            std::int64_t i = 0;
            if (parseObjIndex(token, i) != NumberStatus::Ok) throw error("'" + std::string(token) + "' is not an integer");
            return static_cast<double>(i);
        }
        const std::size_t size = plySize(type);
        if (pos_ + size > bytes_.size()) throw error("the file ends before its last element");
        unsigned char b[8];
        std::memcpy(b, bytes_.data() + pos_, size);
        const std::size_t at = pos_;
        pos_ += size;
        if ((encoding_ == PlyEncoding::BigEndian) == (std::endian::native == std::endian::little))
            std::reverse(b, b + size);
        double value = 0.0;
        switch (type) {
        case PlyType::Int8: value = static_cast<std::int8_t>(b[0]); break;
        case PlyType::Uint8: value = b[0]; break;
        case PlyType::Int16: value = load<std::int16_t>(b); break;
        case PlyType::Uint16: value = load<std::uint16_t>(b); break;
        case PlyType::Int32: value = load<std::int32_t>(b); break;
        case PlyType::Uint32: value = load<std::uint32_t>(b); break;
        case PlyType::Float32: value = load<float>(b); break;
        case PlyType::Float64: value = load<double>(b); break;
        }
        if (!std::isfinite(value) || std::abs(value) > std::numeric_limits<float>::max())
            throw inputError(source_, 0, "at byte " + std::to_string(at) + ": a value that is not a finite number");
        return value;
    }

    // Bytes (binary) or characters (ASCII) left, for checking declared counts against what the file can hold.
    std::size_t remaining() const { return bytes_.size() - std::min(bytes_.size(), position()); }
    bool ascii() const { return encoding_ == PlyEncoding::Ascii; }
    // How many values of `type` can follow: those left on the line (ASCII) or in the file (binary).
    std::size_t room(PlyType type) const {
        return ascii() ? tokens_.size() - token_ : remaining() / plySize(type);
    }

    Error error(const std::string& problem) const {
        if (encoding_ == PlyEncoding::Ascii) return inputError(source_, line_, problem);
        return inputError(source_, 0, "at byte " + std::to_string(pos_) + ": " + problem);
    }

private:
    template <class T> static T load(const unsigned char* b) {
        T v;
        std::memcpy(&v, b, sizeof v);
        return v;
    }
    std::size_t position() const { return encoding_ == PlyEncoding::Ascii ? lines_.offset() : pos_; }

    std::string_view bytes_;
    std::size_t pos_;
    PlyEncoding encoding_;
    const std::string& source_;
    TextLines lines_;
    std::size_t line_ = 0;
    std::vector<std::string_view> tokens_;
    std::size_t token_ = 0;
};

// The fewest bytes one entry of `e` takes in the file: its binary size, or two characters a value in ASCII.
std::size_t minimumEntryBytes(const PlyElement& e, bool ascii) {
    std::size_t n = 0;
    for (const PlyProperty& p : e.properties) n += ascii ? 2 : plySize(p.list ? p.countType : p.type);
    return std::max<std::size_t>(n, 1);
}

void checkDeclared(const PlyElement& e, const PlyValues& values, const std::string& source) {
    const std::size_t least = minimumEntryBytes(e, values.ascii());
    if (e.count > values.remaining() / least)
        throw inputError(source, e.line, "declares " + std::to_string(e.count) + " " + e.name +
                                             " entries, more than the rest of the file can hold");
}

double colorValue(double v, PlyType type) {
    if (isFloatType(type)) return v;
    return v / static_cast<double>((std::uint64_t{1} << (8 * plySize(type))) - 1);
}

} // namespace

PolygonSoup readPly(std::string_view bytes, const std::string& source) {
    const PlyHeader header = readHeader(bytes, source);
    PlyValues values(bytes, header, source);
    PolygonSoup soup;
    std::uint64_t vertexCount = 0;
    bool haveVertices = false;
    for (const PlyElement& e : header.elements) {
        checkDeclared(e, values, source);
        const bool isVertex = e.name == "vertex", isFace = e.name == "face";
        if (isVertex && haveVertices) throw inputError(source, e.line, "a second vertex element");
        if (isFace && !haveVertices) throw inputError(source, e.line, "faces before the vertex element");
        std::vector<VertexRole> roles;
        std::size_t faceList = e.properties.size();
        if (isVertex) {
            for (const PlyProperty& p : e.properties) {
                roles.push_back(p.list ? VertexRole::None : vertexRole(p.name));
            }
            const auto has = [&](VertexRole r) { return std::find(roles.begin(), roles.end(), r) != roles.end(); };
            if (!has(VertexRole::X) || !has(VertexRole::Y) || !has(VertexRole::Z))
                throw inputError(source, e.line, "the vertex element has no x, y and z properties");
            const bool normals = has(VertexRole::Nx) && has(VertexRole::Ny) && has(VertexRole::Nz);
            const bool colors = has(VertexRole::Red) && has(VertexRole::Green) && has(VertexRole::Blue);
            const bool texcoords = has(VertexRole::U) && has(VertexRole::V);
            for (VertexRole& r : roles) {
                if (!normals && (r == VertexRole::Nx || r == VertexRole::Ny || r == VertexRole::Nz)) r = VertexRole::None;
                if (!colors && (r == VertexRole::Red || r == VertexRole::Green || r == VertexRole::Blue)) r = VertexRole::None;
                if (!texcoords && (r == VertexRole::U || r == VertexRole::V)) r = VertexRole::None;
            }
            soup.positions.resize(3 * e.count);
            if (normals) soup.normals.resize(e.count);
            if (colors) soup.colors.resize(e.count);
            if (texcoords) soup.texcoords.resize(e.count);
            vertexCount = e.count;
            haveVertices = true;
        } else if (isFace) {
            for (std::size_t k = 0; k < e.properties.size(); ++k)
                if (e.properties[k].list && (e.properties[k].name == "vertex_indices" || e.properties[k].name == "vertex_index"))
                    faceList = k;
            if (faceList == e.properties.size())
                throw inputError(source, e.line, "the face element has no vertex_indices list");
            if (isFloatType(e.properties[faceList].type))
                throw inputError(source, e.line, "the face element's vertex indices are not integers");
            soup.faceSizes.reserve(e.count);
        }
        for (std::uint64_t i = 0; i < e.count; ++i) {
            values.beginEntry();
            for (std::size_t k = 0; k < e.properties.size(); ++k) {
                const PlyProperty& p = e.properties[k];
                if (p.list) {
                    const double n = values.number(p.countType);
                    if (n < 0 || n != std::floor(n)) throw values.error("a list of negative length");
                    if (n > static_cast<double>(values.room(p.type)))
                        throw values.error(values.ascii() ? "a list longer than the values on its line"
                                                          : "a list longer than the rest of the file can hold");
                    const auto count = static_cast<std::size_t>(n);
                    if (isFace && k == faceList) {
                        if (count < 3) throw values.error("a face of fewer than 3 vertices");
                        for (std::size_t c = 0; c < count; ++c) {
                            const double index = values.number(p.type);
                            if (index < 0 || index >= static_cast<double>(vertexCount))
                                throw values.error("vertex index " + std::to_string(static_cast<std::int64_t>(index)) +
                                                   " is out of range (" + std::to_string(vertexCount) + " vertices)");
                            soup.corners.push_back(static_cast<std::uint32_t>(index));
                        }
                        soup.faceSizes.push_back(static_cast<std::uint32_t>(count));
                    } else {
                        for (std::size_t c = 0; c < count; ++c) values.number(p.type);
                    }
                    continue;
                }
                const double v = values.number(p.type);
                if (!isVertex) continue;
                switch (roles[k]) {
                case VertexRole::X: soup.positions[3 * i] = v; break;
                case VertexRole::Y: soup.positions[3 * i + 1] = v; break;
                case VertexRole::Z: soup.positions[3 * i + 2] = v; break;
                case VertexRole::Nx: soup.normals[i].x = static_cast<float>(v); break;
                case VertexRole::Ny: soup.normals[i].y = static_cast<float>(v); break;
                case VertexRole::Nz: soup.normals[i].z = static_cast<float>(v); break;
                case VertexRole::Red: soup.colors[i].r = static_cast<float>(colorValue(v, p.type)); break;
                case VertexRole::Green: soup.colors[i].g = static_cast<float>(colorValue(v, p.type)); break;
                case VertexRole::Blue: soup.colors[i].b = static_cast<float>(colorValue(v, p.type)); break;
                case VertexRole::U: soup.texcoords[i].x = static_cast<float>(v); break;
                case VertexRole::V: soup.texcoords[i].y = static_cast<float>(v); break;
                case VertexRole::None: break;
                }
            }
            values.endEntry();
        }
    }
    if (!haveVertices) throw inputError(source, 0, "no vertices: the PLY file has no vertex element");
    return soup;
}

} // namespace vkmorph
