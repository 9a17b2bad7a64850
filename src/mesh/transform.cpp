#include "mesh/transform.h"

#include <utility>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

namespace vkmorph {

bool Transform::isIdentity() const {
    return translate == glm::vec3(0.0f) && rotateDegrees == glm::vec3(0.0f) && scale == glm::vec3(1.0f);
}

glm::mat4 Transform::matrix(const glm::vec3& pivot) const {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), translate + pivot);
    m = glm::rotate(m, glm::radians(rotateDegrees.z), glm::vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(rotateDegrees.y), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(rotateDegrees.x), glm::vec3(1, 0, 0));
    m = glm::scale(m, scale);
    return glm::translate(m, -pivot);
}

void applyTransform(Mesh& mesh, const Transform& transform, const glm::vec3& pivot) {
    if (transform.isIdentity()) return;
    glm::mat4 m = transform.matrix(pivot);
    glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(m)));
    for (glm::vec3& p : mesh.positions) p = glm::vec3(m * glm::vec4(p, 1.0f));
    for (glm::vec3& n : mesh.normals) {
        glm::vec3 t = normalMatrix * n;
        float length = glm::length(t);
        n = length > 0.0f ? t / length : glm::vec3(0, 0, 1);
    }
    if (transform.scale.x * transform.scale.y * transform.scale.z < 0.0f)
        for (std::size_t i = 0; i + 2 < mesh.triangles.size(); i += 3) std::swap(mesh.triangles[i + 1], mesh.triangles[i + 2]);
}

} // namespace vkmorph
