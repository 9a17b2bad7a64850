// glTF 2.0 (.gltf with external or embedded buffers, .glb) into MeshData, through tinygltf. Only gltf_loader.cpp
// includes tinygltf's header.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/scene.h"

namespace vkmorph {

// Every mesh primitive of the default scene (or the first), placed by its node's transform through the whole
// hierarchy, one MeshData: triangles, strips and fans as triangles, lines as edges, points as points; indices of
// any component type or none; sparse accessors; normalized integer attributes and KHR_mesh_quantization;
// NORMAL, COLOR_0, TEXCOORD_0 (V turned to OBJ's upward convention). The morph targets (POSITION and NORMAL
// deltas) of the first mesh instance with targets, its weights and the weights animations are in mesh.scene.
// `file` is where the glTF lies (buffers and images are read beside it); null for bytes from memory, which then
// must hold their buffers (GLB or data: URIs). Throws an Input error naming `sourceName` and the problem.
MeshData loadGltf(std::string_view bytes, const std::string& sourceName, const std::filesystem::path* file,
                      std::vector<std::string>* warnings);

} // namespace vkmorph
