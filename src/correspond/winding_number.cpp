#include "correspond/winding_number.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace vkmorph {
namespace {

constexpr std::uint32_t kWindingLeafSize = 8;
constexpr double kFourPi = 4.0 * 3.14159265358979323846;

// The signed solid angle of triangle (a, b, c) seen from the origin (Van Oosterom & Strackee 1983).
double solidAngle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
    double numerator = glm::dot(a, glm::cross(b, c));
    double denominator = la * lb * lc + glm::dot(a, b) * lc + glm::dot(b, c) * la + glm::dot(c, a) * lb;
    return 2.0 * std::atan2(numerator, denominator);
}

} // namespace

WindingNumber::WindingNumber(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& triangles) {
    std::size_t count = triangles.size() / 3;
    if (count == 0) return;
    std::vector<glm::vec3> centroids(count);
    corners_.resize(count * 3);
    for (std::size_t t = 0; t < count; ++t) {
        for (int k = 0; k < 3; ++k) corners_[3 * t + k] = positions[triangles[3 * t + k]];
        centroids[t] = (corners_[3 * t] + corners_[3 * t + 1] + corners_[3 * t + 2]) / 3.0f;
    }
    nodes_.reserve(2 * (count / kWindingLeafSize + 1));
    nodes_.emplace_back();
    build(0, 0, std::uint32_t(count), centroids);
}

void WindingNumber::build(std::uint32_t node, std::uint32_t begin, std::uint32_t end,
                          std::vector<glm::vec3>& centroids) {
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    glm::dvec3 dipole(0.0), weighted(0.0);
    double area = 0;
    for (std::uint32_t t = begin; t < end; ++t) {
        glm::dvec3 a = corners_[3 * t], b = corners_[3 * t + 1], c = corners_[3 * t + 2];
        glm::dvec3 n = 0.5 * glm::cross(b - a, c - a);
        double s = glm::length(n);
        dipole += n;
        weighted += s * glm::dvec3(centroids[t]);
        area += s;
        lo = glm::min(lo, centroids[t]);
        hi = glm::max(hi, centroids[t]);
    }
    glm::dvec3 center = area > 0 ? weighted / area : glm::dvec3(lo + hi) * 0.5;
    double radius = 0;
    for (std::uint32_t k = 3 * begin; k < 3 * end; ++k)
        radius = std::max(radius, glm::length(glm::dvec3(corners_[k]) - center));
    nodes_[node].center = center;
    nodes_[node].dipole = dipole;
    nodes_[node].radius = radius;
    if (end - begin <= kWindingLeafSize) {
        nodes_[node].first = begin;
        nodes_[node].count = end - begin;
        return;
    }
    // Median split of the centroids along the longest axis of their box.
    glm::vec3 extent = hi - lo;
    int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
    std::vector<std::uint32_t> order(end - begin);
    std::iota(order.begin(), order.end(), begin);
    auto middle = order.begin() + std::ptrdiff_t(order.size() / 2);
    std::nth_element(order.begin(), middle, order.end(), [&](std::uint32_t x, std::uint32_t y) {
        return centroids[x][axis] < centroids[y][axis] || (centroids[x][axis] == centroids[y][axis] && x < y);
    });
    std::vector<glm::vec3> corners(order.size() * 3), moved(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        for (int k = 0; k < 3; ++k) corners[3 * i + k] = corners_[3 * order[i] + k];
        moved[i] = centroids[order[i]];
    }
    std::copy(corners.begin(), corners.end(), corners_.begin() + std::ptrdiff_t(3 * begin));
    std::copy(moved.begin(), moved.end(), centroids.begin() + std::ptrdiff_t(begin));
    std::uint32_t split = begin + std::uint32_t(order.size() / 2);
    std::uint32_t left = std::uint32_t(nodes_.size());
    nodes_[node].first = left;
    nodes_[node].count = 0;
    nodes_.emplace_back();
    nodes_.emplace_back();
    build(left, begin, split, centroids);
    build(left + 1, split, end, centroids);
}

double WindingNumber::at(const glm::vec3& point, double accuracy) const {
    if (nodes_.empty()) return 0.0;
    glm::dvec3 p = point;
    double total = 0;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        glm::dvec3 d = node.center - p;
        double distance = glm::length(d);
        if (accuracy > 0 && distance > accuracy * node.radius) {
            total += glm::dot(d, node.dipole) / (distance * distance * distance); // solid angle of the dipole
            continue;
        }
        if (node.count > 0) {
            for (std::uint32_t t = node.first; t < node.first + node.count; ++t)
                total += solidAngle(glm::dvec3(corners_[3 * t]) - p, glm::dvec3(corners_[3 * t + 1]) - p,
                                    glm::dvec3(corners_[3 * t + 2]) - p);
            continue;
        }
        stack[top++] = node.first;
        stack[top++] = node.first + 1;
    }
    return total / kFourPi;
}

} // namespace vkmorph
