// Wavefront OBJ files into MeshData.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/mesh.h"

namespace vkmorph {

// Reads and parses the OBJ file at `path`; material libraries (`mtllib`) are looked for beside it. Throws an Input
// Error naming the path when the file is missing, a directory or unreadable, and whatever parseObj throws.
// Harmless oddities (a material library that is not there) are appended to `warnings`, each naming the file.
MeshData loadObj(const std::filesystem::path& path, std::vector<std::string>* warnings = nullptr);

// The OBJ file at `path` whose bytes readMeshBytes has read already (its line lengths checked as they came;
// material libraries are looked for beside it).
MeshData loadObjBytes(std::string_view bytes, const std::filesystem::path& path,
                      std::vector<std::string>* warnings = nullptr);

// Parses OBJ text held in memory; `sourceName` is what messages call it. Material libraries are not read (there
// is no directory to read them from). Throws an Input Error "sourceName:line: problem" for the first thing wrong:
// no vertices, binary data, a line longer than 16 MiB (kMaxObjLineBytes), a coordinate that is not a finite number,
// an index that is 0 or out of range, a face of fewer than 3 vertices. loadObj stops reading at a line that long.
//
// One mesh vertex per `v` line, in file order. Faces are ear-clipped into triangles; edges are those of the faces
// as written plus the `l` segments; points those of `p` elements (every vertex, for a file of bare vertices).
// Normals: the file's `vn` as the faces use them, else area-weighted from the triangles.
//
// Two readers give the same mesh (the tests compare them on every OBJ test file). `Fast` reads the text in one
// pass split across the cores (mesh/obj_fast.h) and leaves to the careful one whatever it does not handle,
// errors above all; `Careful` always reads it with the checking pass (mesh/obj_scan.h) and tinyobjloader.
// tinyobjloader reads the material libraries either way.
enum class ObjReader { Fast, Careful };
MeshData parseObj(std::string_view bytes, const std::string& sourceName, std::vector<std::string>* warnings = nullptr,
                  ObjReader reader = ObjReader::Fast);

} // namespace vkmorph
