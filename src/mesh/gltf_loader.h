// glTF 2.0 (.gltf with external or embedded buffers, .glb) into MeshData, through tinygltf. Only gltf_loader.cpp
// includes tinygltf's header.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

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

namespace vkmorph {

// A morph as glTF blend shapes: one mesh (the base) whose targets reach other shapes of the same vertices, and a
// LINEAR weights animation.
struct GltfMorphOut {
    std::vector<glm::vec3> positions, normals, colors; // colors empty or one per vertex
    std::vector<glm::vec2> texcoords;                  // empty or one per vertex (OBJ's V upward)
    std::vector<std::uint32_t> triangles;
    std::vector<std::vector<glm::vec3>> targetPositions, targetNormals; // absolute shapes, one per vertex each
    std::vector<std::string> targetNames;
    std::vector<float> times;   // seconds; empty: no animation
    std::vector<float> weights; // targets per time
};

// The file's bytes: GLB when `binary`, else glTF JSON with its buffer in a data: URI.
std::vector<std::uint8_t> encodeGltf(const GltfMorphOut& morph, bool binary);

} // namespace vkmorph
