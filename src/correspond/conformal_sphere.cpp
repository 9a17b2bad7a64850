#include "correspond/conformal_sphere.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include "mesh/edge_key.h"

namespace vkmorph {

namespace {

constexpr std::uint32_t none = 0xffffffffu;
constexpr std::uint32_t onRim = none - 1, atPole = none - 2; // in place of an unknown's index
// Tutte solves: the first and the reweighted ones. Fixed, so that the embedding never depends on a stopping test
// that rounding could tip; the stretch falls little after the sixth on the test meshes.
// Tutte solves: the first and the reweighted ones. Fixed, so that the embedding never depends on a stopping test
// that rounding could tip; on the test meshes the distortion still falls a little at the last.
constexpr int solveCount = 8;
constexpr double pi = 3.14159265358979323846;


double det(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) { return glm::dot(a, glm::cross(b, c)); }

// Inverse stereographic projection from the north pole: the origin goes to the south pole, the unit circle to the
// equator, far points near (0, 0, 1). It maps the plane seen from +z mirrored onto the sphere seen from outside.
glm::dvec3 unproject(const glm::dvec2& q) {
    const double r2 = glm::dot(q, q);
    return glm::dvec3(2.0 * q.x, 2.0 * q.y, r2 - 1.0) / (r2 + 1.0);
}

// The mesh, scaled to the sphere's area 4π, with its edges and the triangles around each vertex.
struct Surface {
    std::size_t vertices = 0;
    const std::vector<std::uint32_t>* triangles = nullptr;
    std::vector<glm::dvec3> positions;     // scaled
    std::vector<double> triangleArea;      // scaled: they sum to 4π
    std::vector<double> vertexArea;        // a third of each triangle around the vertex
    std::vector<std::uint64_t> edges;      // undirected, u < v, sorted
    std::vector<std::uint32_t> cornerEdge; // per corner c: the edge from corner c to the next corner
    std::vector<std::uint32_t> triStart, vertexTris; // CSR: the triangles around each vertex
    std::vector<std::uint32_t> ringStart, ring;      // CSR: the neighbours of each vertex

    std::uint32_t corner(std::size_t t, int k) const { return (*triangles)[3 * t + k]; }
    std::size_t triangleCount() const { return triangles->size() / 3; }
};

// Checks that the mesh is a closed, consistently wound genus-0 manifold with every vertex used, and fills s.
bool prepare(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& tris, Surface& s,
             std::string& why) {
    const std::size_t n = positions.size(), m = tris.size() / 3;
    if (tris.size() % 3 != 0 || m < 4 || n < 4) return why = "fewer than 4 triangles", false;
    std::vector<std::uint8_t> used(n, 0);
    for (const std::uint32_t v : tris) {
        if (v >= n) return why = "a corner out of range", false;
        used[v] = 1;
    }
    if (std::find(used.begin(), used.end(), 0) != used.end()) return why = "a vertex in no triangle", false;
    std::vector<std::uint64_t> directed(tris.size());
    for (std::size_t c = 0; c < tris.size(); ++c) {
        const std::uint32_t u = tris[c], v = tris[c - c % 3 + (c % 3 + 1) % 3];
        if (u == v) return why = "a degenerate triangle", false;
        directed[c] = directedKey(u, v);
    }
    std::vector<std::uint64_t> sorted = directed;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
        return why = "not a consistently wound manifold", false;
    for (const std::uint64_t e : sorted)
        if (!std::binary_search(sorted.begin(), sorted.end(), (e << 32) | (e >> 32))) return why = "not closed", false;
    if (long(n) - long(tris.size() / 2) + long(m) != 2) return why = "not genus 0", false;

    s.vertices = n;
    s.triangles = &tris;
    for (const std::uint64_t e : sorted)
        if ((e >> 32) < (e & 0xffffffffu)) s.edges.push_back(e);
    s.cornerEdge.resize(tris.size());
    for (std::size_t c = 0; c < tris.size(); ++c) {
        const std::uint32_t u = tris[c], v = tris[c - c % 3 + (c % 3 + 1) % 3];
        const std::uint64_t key = edgeKey(u, v);
        s.cornerEdge[c] = static_cast<std::uint32_t>(std::lower_bound(s.edges.begin(), s.edges.end(), key) -
                                                     s.edges.begin());
    }
    s.triStart.assign(n + 1, 0);
    for (const std::uint32_t v : tris) ++s.triStart[v + 1];
    for (std::size_t v = 0; v < n; ++v) s.triStart[v + 1] += s.triStart[v];
    s.vertexTris.resize(tris.size());
    {
        std::vector<std::uint32_t> fill(s.triStart.begin(), s.triStart.end() - 1);
        for (std::uint32_t c = 0; c < tris.size(); ++c) s.vertexTris[fill[tris[c]]++] = c / 3;
    }
    s.ringStart.assign(n + 1, 0);
    for (const std::uint64_t e : s.edges) ++s.ringStart[(e >> 32) + 1], ++s.ringStart[(e & 0xffffffffu) + 1];
    for (std::size_t v = 0; v < n; ++v) s.ringStart[v + 1] += s.ringStart[v];
    s.ring.resize(2 * s.edges.size());
    {
        std::vector<std::uint32_t> fill(s.ringStart.begin(), s.ringStart.end() - 1);
        for (const std::uint64_t e : s.edges) {
            const auto u = static_cast<std::uint32_t>(e >> 32), v = static_cast<std::uint32_t>(e & 0xffffffffu);
            s.ring[fill[u]++] = v;
            s.ring[fill[v]++] = u;
        }
    }

    double area = 0.0;
    s.triangleArea.resize(m);
    for (std::size_t t = 0; t < m; ++t) {
        const glm::dvec3 p0 = positions[tris[3 * t]], p1 = positions[tris[3 * t + 1]], p2 = positions[tris[3 * t + 2]];
        s.triangleArea[t] = 0.5 * glm::length(glm::cross(p1 - p0, p2 - p0));
        area += s.triangleArea[t];
    }
    if (!(area > 0.0) || !std::isfinite(area)) return why = "no area", false;
    const double scale = std::sqrt(4.0 * pi / area);
    s.positions.resize(n);
    for (std::size_t v = 0; v < n; ++v) s.positions[v] = scale * glm::dvec3(positions[v]);
    s.vertexArea.assign(n, 0.0);
    for (std::size_t t = 0; t < m; ++t) {
        s.triangleArea[t] *= scale * scale;
        for (int k = 0; k < 3; ++k) s.vertexArea[tris[3 * t + k]] += s.triangleArea[t] / 3.0;
    }
    return true;
}

// The first weights: symmetrised mean-value weights (Floater 2003), w_ij = (tan(α/2) + tan(β/2)) / |p_i - p_j| summed
// over both directions, α and β the angles at one end beside the edge. Positive for every triangle; near-degenerate
// triangles are kept from giving infinite or vanishing weights.
std::vector<double> meanValueWeights(const Surface& s) {
    std::vector<double> w(s.edges.size(), 0.0);
    for (std::size_t t = 0; t < s.triangleCount(); ++t)
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 p = s.positions[s.corner(t, k)];
            const glm::dvec3 a = s.positions[s.corner(t, (k + 1) % 3)] - p;
            const glm::dvec3 b = s.positions[s.corner(t, (k + 2) % 3)] - p;
            const double la = glm::length(a), lb = glm::length(b);
            const double sine = glm::length(glm::cross(a, b)), cosine = glm::dot(a, b);
            // tan(γ/2) = sin γ / (1 + cos γ), at most 1e3 (γ within 0.1° of a straight angle)
            const double half = std::min(1e3, sine / std::max(la * lb + cosine, 1e-3 * la * lb));
            w[s.cornerEdge[3 * t + k]] += half / std::max(la, 1e-12);              // edge k -> k + 1
            w[s.cornerEdge[3 * t + (k + 2) % 3]] += half / std::max(lb, 1e-12);    // edge k + 2 -> k
        }
    std::vector<double> sorted = w;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double floor = 1e-6 * std::max(sorted[sorted.size() / 2], 1e-300);
    for (double& x : w) x = std::max(x, floor);
    return w;
}

struct Quality {
    std::size_t flipped = 0;
    double area = std::numeric_limits<double>::infinity(); // area distortion (SphereMapStats::areaDistortion)
    double stretch = std::numeric_limits<double>::infinity(); // L2 stretch
    double smallestArea = 0.0;
};

// How far the chord triangles are from an area-preserving map, and whether any is flipped. Per triangle, into
// *areaRatio: its surface area over its area on the sphere (both summing to about 4π).
Quality measure(const Surface& s, const std::vector<glm::dvec3>& sphere, std::vector<double>* areaRatio) {
    Quality q;
    q.smallestArea = std::numeric_limits<double>::infinity();
    double area = 0.0, stretch = 0.0;
    if (areaRatio) areaRatio->resize(s.triangleCount());
    for (std::size_t t = 0; t < s.triangleCount(); ++t) {
        const glm::dvec3 &u1 = sphere[s.corner(t, 0)], &u2 = sphere[s.corner(t, 1)], &u3 = sphere[s.corner(t, 2)];
        q.flipped += !(det(u1, u2, u3) > 0.0);
        const glm::dvec3 e1 = u2 - u1, e2 = u3 - u1;
        const double l1 = glm::length(e1), twice = glm::length(glm::cross(e1, e2));
        double ratio = 1e30, l2 = 1e30;
        if (l1 > 0.0 && twice > 1e-300) {
            ratio = std::min(1e30, s.triangleArea[t] / (0.5 * twice));
            // Sander et al.'s L2 stretch: the chord triangle in its own frame is (0, 0), (l1, 0), (s3, t3), twice
            // its area l1 t3; the Jacobian's columns onto the surface triangle are ds and dt.
            const double s3 = glm::dot(e2, e1) / l1, t3 = twice / l1;
            const glm::dvec3 &p1 = s.positions[s.corner(t, 0)], &p2 = s.positions[s.corner(t, 1)],
                             &p3 = s.positions[s.corner(t, 2)];
            const glm::dvec3 ds = t3 * (p2 - p1) / twice, dt = ((s3 - l1) * p1 - s3 * p2 + l1 * p3) / twice;
            l2 = std::min(1e30, 0.5 * (glm::dot(ds, ds) + glm::dot(dt, dt)));
        }
        if (areaRatio) (*areaRatio)[t] = ratio;
        area += s.triangleArea[t] * ratio;
        stretch += s.triangleArea[t] * l2;
        q.smallestArea = std::min(q.smallestArea, 1.0 / ratio);
    }
    q.area = std::sqrt(area / (4.0 * pi));
    q.stretch = std::sqrt(stretch / (4.0 * pi));
    return q;
}

// Repairs flipped chord triangles: each corner of one, and then its neighbours, is moved on the sphere to raise
// the smallest det(a, b, c) of the triangles around it (steps along the tangent part of the worst triangle's
// gradient, b x c for the corner a, each kept only if that smallest det grows), until none is flipped. Returns
// how many still are.
std::size_t repairFlips(const Surface& s, std::vector<glm::dvec3>& sphere) {
    auto triangleDet = [&](std::size_t t) {
        return det(sphere[s.corner(t, 0)], sphere[s.corner(t, 1)], sphere[s.corner(t, 2)]);
    };
    auto worstAround = [&](std::uint32_t v, std::size_t* which) {
        double worst = std::numeric_limits<double>::infinity();
        for (std::uint32_t k = s.triStart[v]; k < s.triStart[v + 1]; ++k) {
            const double d = triangleDet(s.vertexTris[k]);
            if (d < worst) worst = d, *which = s.vertexTris[k];
        }
        return worst;
    };
    auto raise = [&](std::uint32_t v) {
        double length = std::numeric_limits<double>::infinity(); // the shortest edge at v
        for (std::uint32_t k = s.ringStart[v]; k < s.ringStart[v + 1]; ++k)
            length = std::min(length, glm::length(sphere[s.ring[k]] - sphere[v]));
        double step = 0.5 * length;
        std::size_t t = 0;
        double worst = worstAround(v, &t);
        for (int iteration = 0; iteration < 30 && step > 1e-6 * length; ++iteration) {
            int c = 0;
            while (s.corner(t, c) != v) ++c;
            glm::dvec3 g = glm::cross(sphere[s.corner(t, (c + 1) % 3)], sphere[s.corner(t, (c + 2) % 3)]);
            g -= glm::dot(g, sphere[v]) * sphere[v];
            if (!(glm::length(g) > 0.0)) return;
            const glm::dvec3 old = sphere[v];
            sphere[v] = glm::normalize(old + step * glm::normalize(g));
            std::size_t next = 0;
            const double now = worstAround(v, &next);
            if (now > worst) {
                worst = now, t = next;
                if (worst > 0.0 && iteration > 3) return;
            } else {
                sphere[v] = old;
                step *= 0.5;
            }
        }
    };
    std::vector<std::uint32_t> bad;
    for (int round = 0; round < 20; ++round) {
        bad.clear();
        for (std::size_t t = 0; t < s.triangleCount(); ++t)
            if (!(triangleDet(t) > 0.0))
                for (int k = 0; k < 3; ++k) bad.push_back(s.corner(t, k));
        if (bad.empty()) return 0;
        std::sort(bad.begin(), bad.end());
        bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
        for (const std::uint32_t v : bad) {
            raise(v);
            if (round > 0)
                for (std::uint32_t k = s.ringStart[v]; k < s.ringStart[v + 1]; ++k) raise(s.ring[k]);
        }
    }
    std::size_t flipped = 0;
    for (std::size_t t = 0; t < s.triangleCount(); ++t) flipped += !(triangleDet(t) > 0.0);
    return flipped;
}

// The Möbius balancing of a planar embedding (the pole at infinity): (log R, τ) such that the points R (p + τ),
// put on the sphere, have their area-weighted centre at the origin. Newton's method with a numerical Jacobian and
// a backtracking line search, from τ = 0 and the R that puts half the area inside the unit circle.
glm::dvec3 balance(const Surface& s, std::uint32_t pole, const std::vector<glm::dvec2>& plane) {
    const std::size_t n = s.vertices;
    auto centre = [&](const glm::dvec3& param) {
        const double r = std::exp(param.x);
        const glm::dvec2 tau(param.y, param.z);
        glm::dvec3 c = s.vertexArea[pole] * glm::dvec3(0.0, 0.0, 1.0);
        for (std::uint32_t v = 0; v < n; ++v)
            if (v != pole) c += s.vertexArea[v] * unproject(r * (plane[v] + tau));
        return c / (4.0 * pi);
    };
    glm::dvec3 param(0.0);
    {
        std::vector<std::pair<double, double>> radii; // (|p|, area)
        radii.reserve(n);
        for (std::uint32_t v = 0; v < n; ++v)
            if (v != pole) radii.push_back({glm::length(plane[v]), s.vertexArea[v]});
        std::sort(radii.begin(), radii.end());
        double sum = 0.0, median = 1.0;
        for (const auto& [r, a] : radii)
            if ((sum += a) >= 2.0 * pi) {
                median = r;
                break;
            }
        param.x = -std::log(std::max(median, 1e-300));
    }
    glm::dvec3 c = centre(param);
    for (int step = 0; step < 40 && glm::length(c) > 1e-12; ++step) {
        glm::dmat3 jacobian;
        for (int i = 0; i < 3; ++i) {
            glm::dvec3 shifted = param;
            const double h = 1e-7 * (i == 0 ? 1.0 : std::exp(-param.x));
            shifted[i] += h;
            jacobian[i] = (centre(shifted) - c) / h;
        }
        if (!(std::abs(glm::determinant(jacobian)) > 1e-300)) break;
        const glm::dvec3 delta = -(glm::inverse(jacobian) * c);
        bool improved = false;
        for (double t = 1.0; t > 1e-4 && !improved; t *= 0.5) {
            const glm::dvec3 tried = param + t * delta;
            const glm::dvec3 ct = centre(tried);
            if (glm::length(ct) < glm::length(c)) param = tried, c = ct, improved = true;
        }
        if (!improved) break;
    }
    return param;
}

} // namespace

std::optional<std::vector<glm::dvec3>> mapOntoSphere(const std::vector<glm::vec3>& positions,
                                                     const std::vector<std::uint32_t>& triangles,
                                                     std::string* whyNot, SphereMapStats* stats) {
    auto refuse = [&](const std::string& why) -> std::optional<std::vector<glm::dvec3>> {
        if (whyNot) *whyNot = why;
        return std::nullopt;
    };
    Surface s;
    std::string why;
    if (!prepare(positions, triangles, s, why)) return refuse(why);
    const std::size_t n = s.vertices;

    // 1. The pole: a vertex with one of the largest stars (within 1 % of the largest: a small star would leave a
    // small cap and long triangles around it), of those the nearest to the centre of the area. The largest alone
    // is a near tie on a regular mesh, and the embedding would jump with rounding; the nearest of several is not.
    // Its link in order: for each triangle (pole, a, b), b follows a, counter-clockwise around the pole seen from
    // outside.
    std::uint32_t pole = 0;
    {
        glm::dvec3 centre(0.0);
        for (std::uint32_t v = 0; v < n; ++v) centre += s.vertexArea[v] * s.positions[v];
        centre /= 4.0 * pi;
        const double largest = *std::max_element(s.vertexArea.begin(), s.vertexArea.end());
        double nearest = std::numeric_limits<double>::infinity();
        for (std::uint32_t v = 0; v < n; ++v) {
            const double d = glm::length(s.positions[v] - centre);
            if (s.vertexArea[v] >= 0.99 * largest && d < nearest) nearest = d, pole = v;
        }
    }
    std::vector<std::uint32_t> link;
    std::vector<double> gap; // the pole's corner angle between link[i] and link[i + 1]
    {
        std::vector<std::pair<std::uint32_t, std::uint32_t>> next;
        std::vector<double> angle;
        for (std::uint32_t k = s.triStart[pole]; k < s.triStart[pole + 1]; ++k) {
            const std::size_t t = s.vertexTris[k];
            int c = 0;
            while (s.corner(t, c) != pole) ++c;
            const std::uint32_t a = s.corner(t, (c + 1) % 3), b = s.corner(t, (c + 2) % 3);
            next.push_back({a, b});
            const glm::dvec3 da = s.positions[a] - s.positions[pole], db = s.positions[b] - s.positions[pole];
            angle.push_back(std::atan2(glm::length(glm::cross(da, db)), glm::dot(da, db)));
        }
        std::vector<std::size_t> order(next.size());
        std::iota(order.begin(), order.end(), std::size_t(0));
        std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return next[x] < next[y]; });
        auto find = [&](std::uint32_t a) {
            const auto it = std::lower_bound(order.begin(), order.end(), a,
                                             [&](std::size_t x, std::uint32_t key) { return next[x].first < key; });
            return it != order.end() && next[*it].first == a ? *it : next.size();
        };
        std::uint32_t v = next[order[0]].first; // the lowest-numbered link vertex first
        for (std::size_t i = 0; i < next.size(); ++i) {
            const std::size_t e = find(v);
            if (e == next.size()) return refuse("the link of a vertex is not a cycle");
            link.push_back(v);
            gap.push_back(angle[e]);
            v = next[e].second;
        }
        if (v != link[0]) return refuse("the link of a vertex is not a cycle");
    }

    // 2. The rim on the unit circle, spaced by the pole's corner angles (evenly when one of them would take more
    // than 0.45 of the turn: the origin must stay well inside the rim's polygon).
    const std::size_t k = link.size();
    {
        const double total = std::accumulate(gap.begin(), gap.end(), 0.0);
        const bool even = !(total > 0.0) || *std::max_element(gap.begin(), gap.end()) > 0.45 * total;
        for (double& g : gap) g = even ? 1.0 / double(k) : g / total;
    }
    std::vector<glm::dvec2> plane(n, glm::dvec2(0.0));
    std::vector<std::uint32_t> unknown(n, none);
    {
        double at = 0.0;
        for (std::size_t i = 0; i < k; ++i) {
            plane[link[i]] = {std::cos(2.0 * pi * at), std::sin(2.0 * pi * at)};
            unknown[link[i]] = onRim;
            at += gap[i];
        }
    }
    unknown[pole] = atPole;
    std::vector<std::uint32_t> inner;
    for (std::uint32_t v = 0; v < n; ++v)
        if (unknown[v] == none) {
            unknown[v] = static_cast<std::uint32_t>(inner.size());
            inner.push_back(v);
        }

    // 3. Solve, balance, measure, reweight. The matrix: the weighted Laplacian over the inner vertices, its lower
    // triangle, built once and refilled for each solve.
    std::vector<double> w = meanValueWeights(s);
    using SparseMatrix = Eigen::SparseMatrix<double>;
    const std::size_t ni = inner.size();
    const auto index = [](std::size_t i) { return static_cast<Eigen::Index>(i); };
    SparseMatrix matrix(index(ni), index(ni));
    {
        std::vector<Eigen::Triplet<double>> entries;
        entries.reserve(ni + s.edges.size());
        for (std::size_t i = 0; i < ni; ++i) entries.emplace_back(index(i), index(i), 1.0);
        for (const std::uint64_t e : s.edges) {
            const std::uint32_t iu = unknown[e >> 32], iv = unknown[e & 0xffffffffu];
            if (iu < ni && iv < ni) entries.emplace_back(index(std::max(iu, iv)), index(std::min(iu, iv)), 0.0);
        }
        matrix.setFromTriplets(entries.begin(), entries.end());
    }
    Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower> solver;
    if (ni > 0) solver.analyzePattern(matrix);
    Eigen::MatrixXd rhs(index(ni), 2);

    struct Candidate {
        Quality quality;
        int solve = 0;
        std::vector<glm::dvec3> points;
    };
    std::vector<Candidate> candidates;
    std::vector<glm::dvec3> sphere(n);
    std::vector<double> areaRatio, sigma(n);
    auto place = [&](double r, const glm::dvec2& tau, int solve) {
        for (std::uint32_t v = 0; v < n; ++v)
            sphere[v] = v == pole ? glm::dvec3(0.0, 0.0, 1.0) : glm::normalize(unproject(r * (plane[v] + tau)));
        candidates.push_back({measure(s, sphere, &areaRatio), solve, sphere});
    };
    // The rim circle at radius R bounds a cap of 1 / (1 + R²) of the sphere: R such that the pole's star takes its
    // share. (Where the distortion is even, the centre of the area is then the origin: balanced.)
    const double starShare = std::min(0.5, 3.0 * s.vertexArea[pole] / (4.0 * pi));
    const double rimRadius = std::sqrt(1.0 / starShare - 1.0);

    for (int solve = 0; solve < solveCount; ++solve) {
        if (ni > 0) {
            rhs.setZero();
            matrix.coeffs().setZero();
            for (std::size_t e = 0; e < s.edges.size(); ++e) {
                const auto u = static_cast<std::uint32_t>(s.edges[e] >> 32),
                           v = static_cast<std::uint32_t>(s.edges[e] & 0xffffffffu);
                const std::uint32_t iu = unknown[u], iv = unknown[v];
                if (iu < ni) matrix.coeffRef(index(iu), index(iu)) += w[e];
                if (iv < ni) matrix.coeffRef(index(iv), index(iv)) += w[e];
                if (iu < ni && iv < ni) {
                    matrix.coeffRef(index(std::max(iu, iv)), index(std::min(iu, iv))) -= w[e];
                } else if (iu < ni && iv == onRim) {
                    rhs(index(iu), 0) += w[e] * plane[v].x;
                    rhs(index(iu), 1) += w[e] * plane[v].y;
                } else if (iv < ni && iu == onRim) {
                    rhs(index(iv), 0) += w[e] * plane[u].x;
                    rhs(index(iv), 1) += w[e] * plane[u].y;
                }
            }
            solver.factorize(matrix);
            if (solver.info() != Eigen::Success) return refuse("the Tutte system could not be factorised");
            const Eigen::MatrixXd x = solver.solve(rhs);
            if (solver.info() != Eigen::Success || !x.allFinite())
                return refuse("the Tutte system could not be solved");
            for (std::size_t i = 0; i < ni; ++i) plane[inner[i]] = {x(index(i), 0), x(index(i), 1)};
        }
        if (solve == 0) {
            // The first, near-conformal embedding, Möbius balanced: q = R (p + τ), with R and τ such that the
            // area-weighted centre of the points on the sphere is the origin. Newton's method on (log R, τ),
            // from the R that puts half the area in the southern hemisphere. A candidate of its own.
            const glm::dvec3 param = balance(s, pole, plane);
            place(std::exp(param.x), glm::dvec2(param.y, param.z), 0);
        }
        place(rimRadius, glm::dvec2(0.0), solve);
        if (solve + 1 == solveCount) break;

        // Reweight by the area distortion at each end (after Yoshizawa et al., who use the L2 stretch; the area
        // alone converges faster here): w_ij / sqrt(σ_i σ_j), σ_v the root of the area-weighted mean of surface
        // over sphere area of the triangles around v (but the pole's, whose cap the rim radius sets), relative to
        // their geometric mean and within a factor 1e3 of it, so that one solve never moves too far.
        double logSum = 0.0, areaSum = 0.0;
        for (std::uint32_t v = 0; v < n; ++v) {
            double sum = 0.0, area = 0.0;
            for (std::uint32_t j = s.triStart[v]; j < s.triStart[v + 1]; ++j) {
                const std::uint32_t t = s.vertexTris[j];
                if (s.corner(t, 0) == pole || s.corner(t, 1) == pole || s.corner(t, 2) == pole) continue;
                sum += s.triangleArea[t] * areaRatio[t];
                area += s.triangleArea[t];
            }
            sigma[v] = area > 0.0 ? std::sqrt(sum / area) : 1.0;
            if (v != pole) logSum += s.vertexArea[v] * std::log(sigma[v]), areaSum += s.vertexArea[v];
        }
        const double mean = std::exp(logSum / areaSum);
        for (double& x : sigma) x = std::clamp(x / mean, 1e-3, 1e3);
        for (std::size_t e = 0; e < s.edges.size(); ++e)
            w[e] /= std::sqrt(sigma[s.edges[e] >> 32] * sigma[s.edges[e] & 0xffffffffu]);
        // The weights' scale does not matter: keep the largest 1. No floor: a thin part's weights must be free to
        // fall by many orders of magnitude.
        const double largest = *std::max_element(w.begin(), w.end());
        for (double& x : w) x = std::max(x / largest, 1e-300);
    }

    // 4. The least distorted candidate whose curvature flips (if any) can be repaired; checked.
    std::vector<std::size_t> order(candidates.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
        return candidates[x].quality.area < candidates[y].quality.area;
    });
    std::size_t leastFlipped = std::numeric_limits<std::size_t>::max();
    for (const std::size_t c : order) {
        std::vector<glm::dvec3>& points = candidates[c].points;
        const std::size_t flipped = candidates[c].quality.flipped;
        const std::size_t still = flipped > 0 ? repairFlips(s, points) : 0;
        leastFlipped = std::min(leastFlipped, still);
        if (still > 0) continue;
        for (glm::dvec3& p : points) p = glm::normalize(p);
        const Quality q = measure(s, points, nullptr);
        if (q.flipped > 0) continue;
        bool unit = true;
        for (const glm::dvec3& p : points) unit = unit && std::abs(glm::length(p) - 1.0) < 1e-9;
        if (!unit) continue;
        if (stats) {
            stats->pole = pole;
            stats->solves = solveCount;
            stats->chosen = candidates[c].solve;
            stats->firstAreaDistortion = candidates[0].quality.area;
            stats->areaDistortion = q.area;
            stats->stretch = q.stretch;
            stats->smallestArea = q.smallestArea;
            stats->repairedFlips = flipped;
        }
        return std::move(points);
    }
    return refuse(std::to_string(leastFlipped) + " triangles flipped on the sphere");
}

} // namespace vkmorph
