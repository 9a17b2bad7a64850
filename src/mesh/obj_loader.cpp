#include "mesh/obj_loader.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <istream>
#include <map>
#include <numeric>
#include <new>
#include <optional>
#include <streambuf>

#include <tiny_obj_loader.h>

#include "core/error.h"
#include "core/stage_clock.h"
#include "mesh/mesh_file.h"
#include "mesh/obj_build.h"
#include "mesh/obj_fast.h"
#include "mesh/obj_scan.h"
#include "mesh/obj_text.h"

namespace vkmorph {
namespace {

namespace fs = std::filesystem;

void addWarning(std::vector<std::string>& warnings, std::string warning) {
    if (std::find(warnings.begin(), warnings.end(), warning) == warnings.end()) warnings.push_back(std::move(warning));
}

// Reads `mtllib` files beside the OBJ file. Materials are not used yet, so a missing or broken one is a warning.
class MaterialsBeside : public tinyobj::MaterialReader {
public:
    MaterialsBeside(std::optional<fs::path> directory, const std::string& source, std::vector<std::string>& warnings)
        : directory_(std::move(directory)), source_(source), warnings_(warnings) {}

    bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* materialMap, std::string*, std::string*) override {
        if (!directory_) {
            addWarning(warnings_, source_ + ": material library '" + name + "' not read (no directory to look in)");
            return false;
        }
        const fs::path path = *directory_ / name;
        std::error_code ec;
        std::ifstream in;
        if (fs::is_regular_file(path, ec)) in.open(path);
        if (!in.is_open()) {
            addWarning(warnings_, source_ + ": material library '" + name + "' not found beside it; materials ignored");
            return false;
        }
        std::string mtlWarnings, mtlErrors; // about materials, which are not used
        tinyobj::LoadMtl(materialMap, materials, &in, &mtlWarnings, &mtlErrors);
        return true;
    }

private:
    std::optional<fs::path> directory_;
    const std::string& source_;
    std::vector<std::string>& warnings_;
};

// tinyobjloader reads from a stream; this one reads the text in place instead of copying it into a stringstream.
class ViewStreamBuf : public std::streambuf {
public:
    explicit ViewStreamBuf(std::string_view text) {
        char* begin = const_cast<char*>(text.data()); // only ever read
        setg(begin, begin, begin + text.size());
    }
};

// tinyobjloader's own warnings that say nothing to a user of vkmorph: materials are not used, and the checking
// pass has already rejected what tinyobjloader would warn about otherwise.
bool ignorable(std::string_view warning) {
    return warning.size() < 2 || warning.find("aterial") != std::string_view::npos ||
           warning.starts_with("Empty group name");
}

void keepWarnings(const std::string& tinyobjWarnings, const std::string& source, std::vector<std::string>& warnings) {
    std::string_view rest = tinyobjWarnings;
    while (!rest.empty()) {
        const std::size_t end = std::min(rest.find('\n'), rest.size());
        std::string_view line = rest.substr(0, end);
        rest.remove_prefix(std::min(end + 1, rest.size()));
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.remove_suffix(1);
        if (!ignorable(line)) addWarning(warnings, source + ": " + std::string(line));
    }
}

Error mismatch(const std::string& source, const std::string& what) {
    return Error(ErrorKind::Input, source + ": tinyobjloader and the checking pass disagree about " + what);
}

// What tinyobjloader parsed and the checking pass found, as one set of elements. Throws where the two disagree,
// which would be a bug in one of them rather than in the file.
ObjElements checkedElements(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes,
                            ObjScan&& scan, const std::string& source) {
    const std::size_t n = scan.positionCount;
    if (attrib.vertices.size() != 3 * n || scan.positions.size() != 3 * n)
        throw mismatch(source, "the number of vertices");
    ObjElements e;
    std::size_t cornerCount = 0;
    for (const tinyobj::shape_t& shape : shapes) cornerCount += shape.mesh.indices.size();
    if (cornerCount != std::accumulate(scan.faceSizes.begin(), scan.faceSizes.end(), std::size_t{0}))
        throw mismatch(source, "the number of face vertices");
    e.corners.reserve(cornerCount);
    e.cornerNormals.reserve(cornerCount);
    e.cornerTexcoords.reserve(cornerCount);
    const auto inRange = [](int i, std::size_t count) { return i < 0 || static_cast<std::size_t>(i) < count; };
    for (const tinyobj::shape_t& shape : shapes)
        for (const tinyobj::index_t& c : shape.mesh.indices) {
            if (c.vertex_index < 0 || !inRange(c.vertex_index, n) || !inRange(c.normal_index, attrib.normals.size() / 3) ||
                !inRange(c.texcoord_index, attrib.texcoords.size() / 2))
                throw mismatch(source, "a face index");
            e.corners.push_back(static_cast<std::uint32_t>(c.vertex_index));
            e.cornerNormals.push_back(c.normal_index);
            e.cornerTexcoords.push_back(c.texcoord_index);
        }
    e.positions = std::move(scan.positions);
    e.positionsAsRead = attrib.vertices;
    if (scan.coloredPositions == n && attrib.colors.size() == 3 * n) e.colors = attrib.colors;
    e.normals = attrib.normals;
    e.texcoords = attrib.texcoords;
    e.faceSizes = std::move(scan.faceSizes);
    e.lineSizes = std::move(scan.lineSizes);
    e.lineVertices = std::move(scan.lineVertices);
    e.pointVertices = std::move(scan.pointVertices);
    return e;
}

// tinyobjloader over `text` (the careful path: after the checking pass, which reports what is wrong with file and
// line), or over just the `mtllib` lines (after the fast reader), where it reads the material libraries.
void runTinyobj(std::string_view text, const std::string& source, std::optional<fs::path> directory,
                std::vector<std::string>& warnings, tinyobj::attrib_t& attrib, std::vector<tinyobj::shape_t>& shapes) {
    ViewStreamBuf buffer(text);
    std::istream stream(&buffer);
    std::vector<tinyobj::material_t> materials;
    std::string tinyobjWarnings, tinyobjErrors;
    MaterialsBeside materialReader(std::move(directory), source, warnings);
    // No triangulation: tinyobjloader's own splits concave polygons wrongly.
    const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &tinyobjWarnings, &tinyobjErrors, &stream,
                                     &materialReader, /*triangulate=*/false, /*default_vcols_fallback=*/false);
    if (!ok || !tinyobjErrors.empty())
        throw inputError(source, 0, "tinyobjloader: " + tinyobjErrors.substr(0, tinyobjErrors.find('\n')));
    keepWarnings(tinyobjWarnings, source, warnings);
}

ObjElements readCarefully(std::string_view text, const std::string& source, std::optional<fs::path> directory,
                          std::vector<std::string>& warnings) {
    ObjScan scan = scanObj(text, source);
    const std::string clean = scan.needsCleanText ? cleanObjText(text) : std::string();
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    runTinyobj(scan.needsCleanText ? std::string_view(clean) : text, source, std::move(directory), warnings, attrib,
               shapes);
    return checkedElements(attrib, shapes, std::move(scan), source);
}

MeshData parse(std::string_view bytes, const std::string& source, std::optional<fs::path> directory,
               std::vector<std::string>* warningsOut, ObjReader reader, bool linesChecked) {
    std::vector<std::string> warnings;
    MeshData mesh;
    std::vector<StageTime> stages;
    StageClock clock(stages);
    try {
        std::string decoded;
        const std::string_view text = decodeObjText(bytes, source, decoded, linesChecked);
        clock.lap("check text");
        std::optional<ObjFastResult> fast = reader == ObjReader::Fast ? readObjFast(text) : std::nullopt;
        ObjElements elements;
        if (fast) {
            if (!fast->materialLines.empty()) {
                tinyobj::attrib_t attrib;
                std::vector<tinyobj::shape_t> shapes;
                runTinyobj(fast->materialLines, source, std::move(directory), warnings, attrib, shapes);
            }
            elements = std::move(fast->elements);
        } else {
            elements = readCarefully(text, source, std::move(directory), warnings);
        }
        clock.lap(fast ? "parse (fast reader)" : "parse (checking pass + tinyobjloader)");
        mesh = buildObjMesh(std::move(elements), source, &stages);
        mesh.format = "OBJ";
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw Error(ErrorKind::Runtime, source + ": out of memory while loading");
    } catch (const std::exception& e) {
        throw Error(ErrorKind::Runtime, source + ": " + e.what());
    }
    if (warningsOut) warningsOut->insert(warningsOut->end(), warnings.begin(), warnings.end());
    mesh.loadStages.insert(mesh.loadStages.end(), stages.begin(), stages.end());
    return mesh;
}

} // namespace

MeshData loadObj(const fs::path& path, std::vector<std::string>* warnings) {
    const std::string name = path.string();
    std::string bytes;
    try {
        MeshFormat format = MeshFormat::Obj;
        bytes = readMeshBytes(path, name, format);
    } catch (const std::bad_alloc&) {
        throw Error(ErrorKind::Runtime, name + ": out of memory while reading");
    }
    return loadObjBytes(bytes, path, warnings);
}

MeshData loadObjBytes(std::string_view bytes, const fs::path& path, std::vector<std::string>* warnings) {
    return parse(bytes, path.string(), path.parent_path().empty() ? fs::path(".") : path.parent_path(), warnings,
                 ObjReader::Fast, /*linesChecked=*/true);
}

MeshData parseObj(std::string_view bytes, const std::string& sourceName, std::vector<std::string>* warnings,
                  ObjReader reader) {
    return parse(bytes, sourceName, std::nullopt, warnings, reader, /*linesChecked=*/false);
}

} // namespace vkmorph
