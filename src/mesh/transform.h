// Translate, rotate and scale applied to meshes once, before they are uploaded.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "mesh/mesh.h"

namespace vkmorph {

struct Transform {
    glm::vec3 translate{0.0f};
    glm::vec3 rotateDegrees{0.0f}; // about x, then y, then z
    glm::vec3 scale{1.0f};

    bool isIdentity() const;
    // Scale, then rotate, both about `pivot`, then translate.
    glm::mat4 matrix(const glm::vec3& pivot) const;
};

// Positions transformed, normals by the inverse transpose (renormalised), so non-uniform scale shades right.
// A scale with a negative product mirrors the mesh; its triangles are then re-wound so that outside stays outside.
void applyTransform(Mesh& mesh, const Transform& transform, const glm::vec3& pivot);

} // namespace vkmorph
