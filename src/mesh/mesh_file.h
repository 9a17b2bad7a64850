// Mesh files of every format vkmorph reads: the format found from the extension and the content, then the reader.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/mesh.h"

namespace vkmorph {

enum class MeshFormat { Unknown, Obj, Ply, Stl, Off, Gltf, Glb };

// "OBJ", "PLY", ...
const char* formatName(MeshFormat format);
// What an error about a file of no known format lists.
inline constexpr const char* kFormatsRead = "OBJ, PLY, STL, OFF, glTF (.gltf, .glb)";

// The format of a file named `name` whose first bytes are `head` (`totalSize`: the whole file's size, when known).
// The content decides where it has a signature of a format (`ply`, `glTF` magic, an `OFF` line, JSON, a binary STL
// whose size matches its triangle count, `solid` with facets) or reads as OBJ text; the extension decides
// otherwise. Unknown: neither says.
MeshFormat detectFormat(std::string_view head, const std::filesystem::path& name, std::optional<std::size_t> totalSize);

// Reads the file at `path` (bounded: 1 GiB, and an OBJ line of 16 MiB, as loadObj) and loads it in its format.
// Input errors name the path; a file of no format vkmorph reads is one ("... not a mesh file vkmorph reads: ...").
// glTF files read the buffers they name beside them.
MeshData loadMeshFile(const std::filesystem::path& path, std::vector<std::string>* warnings = nullptr);

// The same for bytes in memory; `sourceName` (its extension too) is what detection and messages use. A glTF held
// in memory has its buffers inside it (a .glb, or data: URIs).
MeshData parseMeshBytes(std::string_view bytes, const std::string& sourceName,
                        std::vector<std::string>* warnings = nullptr);

// The file's bytes, read with the limits above (an OBJ line of 16 MiB only where the content starts as OBJ text);
// `format` gets the format detected.
std::string readMeshBytes(const std::filesystem::path& path, const std::string& name, MeshFormat& format);

} // namespace vkmorph
