#include "correspond/align.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "correspond/winding_number.h"

namespace vkmorph {

namespace {

void transform(MeshData& m, const glm::vec3& center, float scale) {
    for (glm::vec3& p : m.positions) p = (p - center) * scale;
}

// Area-weighted moments of a surface: its centroid and the covariance of its points about it.
struct SurfaceMoments {
    double area = 0.0;
    glm::dvec3 centroid{0.0};
    glm::dmat3 covariance{0.0};
};

SurfaceMoments surfaceMoments(const MeshData& m) {
    SurfaceMoments out;
    glm::dvec3 first(0.0);
    glm::dmat3 second(0.0);
    for (std::size_t i = 0; i + 2 < m.triangles.size(); i += 3) {
        const glm::dvec3 a(m.positions[m.triangles[i]]), b(m.positions[m.triangles[i + 1]]),
            c(m.positions[m.triangles[i + 2]]);
        const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
        const glm::dvec3 sum = a + b + c;
        out.area += area;
        first += area / 3.0 * sum;
        // The integral of x x^T over a triangle: area / 12 (a a^T + b b^T + c c^T + (a + b + c)(a + b + c)^T).
        second += area / 12.0 * (glm::outerProduct(a, a) + glm::outerProduct(b, b) + glm::outerProduct(c, c) +
                                 glm::outerProduct(sum, sum));
    }
    if (out.area > 0.0) {
        out.centroid = first / out.area;
        out.covariance = second / out.area - glm::outerProduct(out.centroid, out.centroid);
    }
    return out;
}

// The principal axes as the columns of a rotation (largest spread first, right-handed).
glm::dmat3 principalAxes(const glm::dmat3& covariance) {
    Eigen::Matrix3d c;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) c(i, j) = covariance[j][i];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(c);
    glm::dmat3 axes(1.0);
    for (int k = 0; k < 3; ++k) // eigenvalues come in increasing order
        for (int i = 0; i < 3; ++i) axes[k][i] = solver.eigenvectors()(i, 2 - k);
    if (glm::determinant(axes) < 0.0) axes[2] = -axes[2];
    return axes;
}

// The 24 rotations that map the coordinate axes onto themselves (signed permutations of determinant 1).
std::vector<glm::dmat3> axisRotations() {
    std::vector<glm::dmat3> out;
    const std::array<std::array<int, 3>, 6> orders = {{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
    for (const auto& order : orders)
        for (int signs = 0; signs < 8; ++signs) {
            glm::dmat3 r(0.0);
            for (int k = 0; k < 3; ++k) r[k][order[k]] = (signs >> k) & 1 ? -1.0 : 1.0;
            if (glm::determinant(r) > 0.0) out.push_back(r);
        }
    return out;
}

// Moves b (turned by `rotation` about its centroid, scaled by `scale`) onto a's centroid at the origin; a is
// centred on its centroid.
void placeRigidly(MeshData& a, MeshData& b, const SurfaceMoments& ma, const SurfaceMoments& mb,
                  const glm::dmat3& rotation, double scale) {
    for (glm::vec3& p : a.positions) p = glm::vec3(glm::dvec3(p) - ma.centroid);
    for (glm::vec3& p : b.positions) p = glm::vec3(scale * (rotation * (glm::dvec3(p) - mb.centroid)));
    for (glm::vec3& n : b.normals) n = glm::vec3(rotation * glm::dvec3(n));
    a.origin = b.origin = glm::dvec3(0.0);
}

// The rigid alignment: a at its centroid; b at it too, scaled to a's spread about it, and turned by the rotation,
// among no turn and the 24 that map b's principal axes onto a's, under which the insides (|winding number| > 1/2)
// overlap most, counted on a 16^3 lattice over both (intersection over union; the first of equals).
void alignPrincipal(MeshData& a, MeshData& b) {
    const SurfaceMoments ma = surfaceMoments(a), mb = surfaceMoments(b);
    const double spreadA = ma.covariance[0][0] + ma.covariance[1][1] + ma.covariance[2][2];
    const double spreadB = mb.covariance[0][0] + mb.covariance[1][1] + mb.covariance[2][2];
    if (!(spreadA > 0.0 && spreadB > 0.0)) { // no surface to measure: as the bounds would
        align(a, b, Alignment::Bounds);
        return;
    }
    const double scale = std::sqrt(spreadA / spreadB);
    std::vector<glm::dmat3> rotations = {glm::dmat3(1.0)};
    const glm::dmat3 axesA = principalAxes(ma.covariance), axesB = principalAxes(mb.covariance);
    for (const glm::dmat3& r : axisRotations()) rotations.push_back(axesA * r * glm::transpose(axesB));

    double radius = 0.0; // about the centroids, b scaled
    for (const glm::vec3& p : a.positions) radius = std::max(radius, glm::length(glm::dvec3(p) - ma.centroid));
    for (const glm::vec3& p : b.positions)
        radius = std::max(radius, scale * glm::length(glm::dvec3(p) - mb.centroid));
    const WindingNumber windingA(a.positions, a.triangles), windingB(b.positions, b.triangles);
    constexpr int kLattice = 16;
    std::vector<glm::dvec3> lattice; // offsets from the centroids
    std::vector<bool> insideA;
    for (int k = 0; k < kLattice; ++k)
        for (int j = 0; j < kLattice; ++j)
            for (int i = 0; i < kLattice; ++i) {
                const glm::dvec3 q = radius * (2.0 * (glm::dvec3(i, j, k) + 0.5) / double(kLattice) - 1.0);
                lattice.push_back(q);
                insideA.push_back(std::abs(windingA.at(glm::vec3(ma.centroid + q))) > 0.5);
            }
    std::size_t best = 0;
    double bestOverlap = -1.0;
    for (std::size_t r = 0; r < rotations.size(); ++r) {
        const glm::dmat3 back = glm::transpose(rotations[r]) / scale;
        std::size_t both = 0, either = 0;
        for (std::size_t n = 0; n < lattice.size(); ++n) {
            const bool inB = std::abs(windingB.at(glm::vec3(mb.centroid + back * lattice[n]))) > 0.5;
            both += inB && insideA[n];
            either += inB || insideA[n];
        }
        const double overlap = either ? double(both) / double(either) : 0.0;
        if (overlap > bestOverlap) bestOverlap = overlap, best = r;
    }
    placeRigidly(a, b, ma, mb, rotations[best], scale);
}

} // namespace

std::string_view alignmentName(Alignment alignment) {
    switch (alignment) {
    case Alignment::None: return "none";
    case Alignment::Center: return "center";
    case Alignment::Bounds: return "bounds";
    case Alignment::Principal: return "principal";
    }
    return "?";
}

std::optional<Alignment> parseAlignment(std::string_view name) {
    for (const auto a : {Alignment::None, Alignment::Center, Alignment::Bounds, Alignment::Principal})
        if (alignmentName(a) == name) return a;
    return std::nullopt;
}

void align(MeshData& a, MeshData& b, Alignment alignment) {
    if (alignment == Alignment::None) {
        // As given: b measured from a's origin (a mesh centred when it was loaded keeps its place).
        if (b.origin != a.origin) {
            const glm::vec3 shift(b.origin - a.origin);
            for (glm::vec3& p : b.positions) p += shift;
            b.origin = a.origin;
        }
        return;
    }
    if (alignment == Alignment::Principal) {
        alignPrincipal(a, b);
        return;
    }
    const Bounds ba = computeBounds(a), bb = computeBounds(b);
    float scale = 1.0f;
    // a keeps its size, so a morph from A looks at A in its own units.
    if (alignment == Alignment::Bounds && bb.diagonal() > 0.0f && ba.diagonal() > 0.0f)
        scale = ba.diagonal() / bb.diagonal();
    transform(a, ba.center(), 1.0f);
    transform(b, bb.center(), scale);
    a.origin = b.origin = glm::dvec3(0.0); // both centred on the origin now
}

} // namespace vkmorph
