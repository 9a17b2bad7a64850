#include "mesh/mesh_file.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <new>

#include "core/error.h"
#include "core/stage_clock.h"
#include "mesh/gltf_loader.h"
#include "mesh/mesh_readers.h"
#include "mesh/obj_loader.h"
#include "mesh/obj_text.h"
#include "mesh/text_lines.h"

namespace vkmorph {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kDetectBytes = 1 << 16; // how much of a file detection looks at

std::string lowerExtension(const fs::path& name) {
    std::string ext = name.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

MeshFormat formatOfExtension(const fs::path& name) {
    const std::string ext = lowerExtension(name);
    if (ext == ".obj") return MeshFormat::Obj;
    if (ext == ".ply") return MeshFormat::Ply;
    if (ext == ".stl") return MeshFormat::Stl;
    if (ext == ".off") return MeshFormat::Off;
    if (ext == ".gltf") return MeshFormat::Gltf;
    if (ext == ".glb") return MeshFormat::Glb;
    return MeshFormat::Unknown;
}

std::string_view withoutUtf8Bom(std::string_view s) { return s.starts_with("\xEF\xBB\xBF") ? s.substr(3) : s; }

// Text whose first line that says anything is an OBJ statement (or a file of blank lines and comments).
bool looksLikeObj(std::string_view head) {
    if (head.starts_with("\xFF\xFE") || head.starts_with("\xFE\xFF")) return true; // UTF-16: only OBJ is read so
    static constexpr std::string_view kStatements[] = {"v",  "vt", "vn", "vp", "f", "l", "p", "o", "g", "s",
                                                        "mtllib", "usemtl", "cstype", "deg", "curv", "surf", "mg"};
    TextLines lines(withoutUtf8Bom(head));
    std::vector<std::string_view> tokens;
    if (!lines.nextTokens(tokens, '#')) return true;
    return std::find(std::begin(kStatements), std::end(kStatements), tokens[0]) != std::end(kStatements);
}

MeshFormat formatOfContent(std::string_view head, std::optional<std::size_t> totalSize) {
    if (head.starts_with("ply\n") || head.starts_with("ply\r")) return MeshFormat::Ply;
    if (head.starts_with("glTF")) return MeshFormat::Glb;
    if (totalSize && *totalSize >= 84 && head.size() >= 84) {
        std::uint32_t count = 0;
        std::memcpy(&count, head.data() + 80, 4);
        if (84 + 50 * std::uint64_t{count} == *totalSize) return MeshFormat::Stl;
    }
    const std::string_view text = withoutUtf8Bom(head);
    const std::size_t first = text.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos) return MeshFormat::Unknown;
    if (text[first] == '{') return MeshFormat::Gltf;
    if (text.substr(first, 5) == "solid" && text.find("facet") != std::string_view::npos) return MeshFormat::Stl;
    TextLines lines(text);
    std::vector<std::string_view> tokens;
    if (lines.nextTokens(tokens, '#')) {
        const std::string_view key = tokens[0];
        if (key == "OFF" || key == "COFF" || key == "NOFF" || key == "CNOFF") return MeshFormat::Off;
    }
    return MeshFormat::Unknown;
}

Error unknownFormat(const std::string& name) {
    return inputError(name, 0, std::string("not a mesh file vkmorph reads: it reads ") + kFormatsRead);
}

MeshData withFormat(MeshData mesh, MeshFormat format) {
    mesh.format = formatName(format);
    return mesh;
}

MeshData parseAs(MeshFormat format, std::string_view bytes, const std::string& name, const fs::path* file,
                 std::vector<std::string>* warnings) {
    try {
        switch (format) {
        case MeshFormat::Obj: return parseObj(bytes, name, warnings);
        case MeshFormat::Ply: return withFormat(buildPolygonMesh(readPly(bytes, name), name), format);
        case MeshFormat::Stl: return withFormat(buildPolygonMesh(readStl(bytes, name), name), format);
        case MeshFormat::Off: return withFormat(buildPolygonMesh(readOff(bytes, name), name), format);
        case MeshFormat::Gltf:
        case MeshFormat::Glb: return loadGltf(bytes, name, file, warnings);
        case MeshFormat::Unknown: break;
        }
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw Error(ErrorKind::Runtime, name + ": out of memory while loading");
    } catch (const std::exception& e) {
        throw Error(ErrorKind::Runtime, name + ": " + e.what());
    }
    throw unknownFormat(name);
}

} // namespace

const char* formatName(MeshFormat format) {
    switch (format) {
    case MeshFormat::Obj: return "OBJ";
    case MeshFormat::Ply: return "PLY";
    case MeshFormat::Stl: return "STL";
    case MeshFormat::Off: return "OFF";
    case MeshFormat::Gltf: return "glTF";
    case MeshFormat::Glb: return "glTF binary (GLB)";
    case MeshFormat::Unknown: break;
    }
    return "unknown";
}

MeshFormat detectFormat(std::string_view head, const fs::path& name, std::optional<std::size_t> totalSize) {
    const MeshFormat content = formatOfContent(head, totalSize);
    if (content != MeshFormat::Unknown) return content;
    const MeshFormat extension = formatOfExtension(name);
    if (extension == MeshFormat::Obj) return extension;
    if (looksLikeObj(head)) return MeshFormat::Obj; // an OBJ file under another name
    return extension;
}

std::string readMeshBytes(const fs::path& path, const std::string& name, MeshFormat& format) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (status.type() == fs::file_type::not_found) throw inputError(name, 0, "no such file");
    if (ec) throw inputError(name, 0, "cannot be read: " + ec.message());
    if (fs::is_directory(status)) throw inputError(name, 0, "is a directory, not a mesh file");
    // A FIFO is fine; a device such as /dev/zero would never end.
    if (!fs::is_regular_file(status) && status.type() != fs::file_type::fifo)
        throw inputError(name, 0, "is not a regular file");
    std::optional<std::size_t> size;
    if (fs::is_regular_file(status)) {
        const std::uintmax_t bytes = fs::file_size(path, ec);
        if (!ec) size = static_cast<std::size_t>(bytes);
        if (size && *size > kMaxObjFileBytes) throw inputError(name, 0, kObjFileTooLarge);
    }

    errno = 0;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw inputError(name, 0, std::string("cannot be read: ") + (errno ? std::strerror(errno) : "open failed"));
    std::string bytes;
    if (size) bytes.reserve(*size); // one allocation, no copies as it grows
    char chunk[kDetectBytes];
    const bool decided = format != MeshFormat::Unknown;
    ObjLineLimit lineLimit; // checked as the bytes come: a file of one endless line stops here, not in the memory
    bool first = true;
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
        const std::string_view piece(chunk, static_cast<std::size_t>(in.gcount()));
        if (first && !decided) format = detectFormat(piece, path, size);
        first = false;
        if (format == MeshFormat::Obj) lineLimit.add(piece, name);
        if (bytes.size() + piece.size() > kMaxObjFileBytes) throw inputError(name, 0, kObjFileTooLarge);
        bytes.append(piece);
    }
    if (in.bad()) throw inputError(name, 0, std::string("cannot be read: ") + (errno ? std::strerror(errno) : "read failed"));
    if (first && !decided) format = detectFormat({}, path, size);
    return bytes;
}

MeshData loadMeshFile(const fs::path& path, std::vector<std::string>* warnings) {
    const std::string name = path.string();
    MeshFormat format = MeshFormat::Unknown;
    std::string bytes;
    std::vector<StageTime> stages;
    StageClock clock(stages);
    try {
        bytes = readMeshBytes(path, name, format);
    } catch (const std::bad_alloc&) {
        throw Error(ErrorKind::Runtime, name + ": out of memory while reading");
    }
    if (format == MeshFormat::Unknown && !bytes.empty()) {
        // A stream's size is known only now: a binary STL is recognised by it.
        format = detectFormat(std::string_view(bytes).substr(0, kDetectBytes), path, bytes.size());
    }
    clock.lap("read");
    MeshData mesh = format == MeshFormat::Obj ? loadObjBytes(bytes, path, warnings)
                                              : parseAs(format, bytes, name, &path, warnings);
    if (mesh.loadStages.empty()) clock.lap("parse and build");
    stages.insert(stages.end(), mesh.loadStages.begin(), mesh.loadStages.end());
    mesh.loadStages = std::move(stages);
    return mesh;
}

MeshData parseMeshBytes(std::string_view bytes, const std::string& sourceName, std::vector<std::string>* warnings) {
    const MeshFormat format = detectFormat(bytes.substr(0, kDetectBytes), sourceName, bytes.size());
    return parseAs(format, bytes, sourceName, nullptr, warnings);
}

} // namespace vkmorph
