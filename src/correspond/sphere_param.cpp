#include "correspond/sphere_param.h"

#include "correspond/conformal_sphere.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <queue>
#include <unordered_map>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include "mesh/edge_key.h"

namespace vkmorph {

namespace {

constexpr std::uint32_t none = 0xffffffffu;
constexpr double maxFilledArea = 0.05; // of the surface's own area
// SphereLocator's walk takes a direction as inside a triangle when none of its weights is below -walkTolerance.
// The weights of a direction inside a chord triangle sum to about the triangle's det(a, b, c) (twice its area), so
// a triangle whose det is not above the tolerance cannot be told from its neighbours: the cut treats such a
// triangle as it does a flipped one (a thin part crushed to specks by the Tutte map, the screwdriver's shaft).
constexpr double walkTolerance = 1e-15;
constexpr double smallestDet = walkTolerance;


struct DisjointSets {
    std::vector<std::uint32_t> parent;
    explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
    std::uint32_t find(std::uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    }
    void join(std::uint32_t x, std::uint32_t y) { parent[find(x)] = find(y); }
};

// Pieces of surface: triangles are connected when they share a vertex (as `vkmorph info` counts components).
std::size_t pieceCount(const MeshData& m) {
    DisjointSets pieces(m.positions.size());
    for (std::size_t c = 0; c < m.triangles.size(); ++c)
        pieces.join(m.triangles[c], m.triangles[c - c % 3 + (c % 3 + 1) % 3]);
    std::size_t count = 0;
    for (std::uint32_t v = 0; v < m.positions.size(); ++v) count += pieces.find(v) == v;
    return count;
}

// Appends a vertex to m with the attributes of `weights` of the given vertices (normals renormalised).
std::uint32_t appendBlend(MeshData& m, const std::vector<std::uint32_t>& of, const std::vector<float>& weights) {
    glm::vec3 p(0.0f), n(0.0f), c(0.0f);
    glm::vec2 uv(0.0f);
    for (std::size_t i = 0; i < of.size(); ++i) {
        p += weights[i] * m.positions[of[i]];
        n += weights[i] * m.normals[of[i]];
        if (!m.texcoords.empty()) uv += weights[i] * m.texcoords[of[i]];
        if (!m.colors.empty()) c += weights[i] * m.colors[of[i]];
    }
    const float len = glm::length(n);
    const auto v = static_cast<std::uint32_t>(m.positions.size());
    m.positions.push_back(p);
    m.normals.push_back(len > 1e-12f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f));
    if (!m.texcoords.empty()) m.texcoords.push_back(uv);
    if (!m.colors.empty()) m.colors.push_back(c);
    return v;
}

double det(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) { return glm::dot(a, glm::cross(b, c)); }

// For each corner 3t + k, the triangle across edge (corner k, corner k + 1); none on a boundary. Each undirected
// edge must be used at most twice (a manifold): sorted by edge, the two sides of one edge sit together.
std::vector<std::uint32_t> neighbours(const std::vector<std::uint32_t>& tris) {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> sides(tris.size());
    for (std::uint32_t c = 0; c < tris.size(); ++c) sides[c] = {edgeKey(tris[c], tris[c - c % 3 + (c % 3 + 1) % 3]), c};
    std::sort(sides.begin(), sides.end());
    std::vector<std::uint32_t> out(tris.size(), none);
    for (std::size_t i = 0; i + 1 < sides.size(); ++i)
        if (sides[i].first == sides[i + 1].first) {
            out[sides[i].second] = sides[i + 1].second / 3;
            out[sides[i + 1].second] = sides[i].second / 3;
            ++i;
        }
    return out;
}

// Splits the listed edges at their midpoints, re-splitting each triangle by the 1-, 2- or 3-edge pattern; the
// pieces inherit the triangle's entry of every per-triangle array in `perTriangle`.
void splitEdges(MeshData& m, const std::vector<std::uint64_t>& edges,
                const std::vector<std::vector<std::uint8_t>*>& perTriangle) {
    std::unordered_map<std::uint64_t, std::uint32_t> mid;
    for (const std::uint64_t e : edges) {
        const auto u = static_cast<std::uint32_t>(e >> 32), v = static_cast<std::uint32_t>(e & 0xffffffffu);
        if (!mid.count(e)) mid[e] = appendBlend(m, {u, v}, {0.5f, 0.5f});
    }
    std::vector<std::uint32_t> out;
    std::vector<std::vector<std::uint8_t>> arrays(perTriangle.size());
    for (std::size_t t = 0; t < m.triangles.size() / 3; ++t) {
        std::uint32_t c[3] = {m.triangles[3 * t], m.triangles[3 * t + 1], m.triangles[3 * t + 2]}, s[3];
        int count = 0;
        for (int k = 0; k < 3; ++k) {
            const auto it = mid.find(edgeKey(c[k], c[(k + 1) % 3]));
            s[k] = it == mid.end() ? none : it->second;
            count += s[k] != none;
        }
        const std::size_t before = out.size();
        auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t d) { out.insert(out.end(), {a, b, d}); };
        auto rotate = [&] {
            std::rotate(c, c + 1, c + 3);
            std::rotate(s, s + 1, s + 3);
        };
        if (count == 0) emit(c[0], c[1], c[2]);
        else if (count == 1) {
            while (s[0] == none) rotate();
            emit(c[0], s[0], c[2]);
            emit(s[0], c[1], c[2]);
        } else if (count == 2) {
            while (s[2] != none) rotate();
            emit(s[0], c[1], s[1]);
            emit(c[0], s[0], s[1]);
            emit(c[0], s[1], c[2]);
        } else {
            emit(c[0], s[0], s[2]);
            emit(s[0], c[1], s[1]);
            emit(s[2], s[1], c[2]);
            emit(s[0], s[1], s[2]);
        }
        for (std::size_t i = 0; i < perTriangle.size(); ++i)
            arrays[i].insert(arrays[i].end(), (out.size() - before) / 3, (*perTriangle[i])[t]);
    }
    m.triangles = std::move(out);
    for (std::size_t i = 0; i < perTriangle.size(); ++i) *perTriangle[i] = std::move(arrays[i]);
}

// The Laplacian L x = b of the unknowns, in 2 columns (x holds the answer): rows deg[i] x_i - sum over unknown
// neighbours j of x_j, with deg the full degree (rim neighbours included), so L is symmetric positive definite. A
// sparse Cholesky factorisation (LDLᵀ, fill-reducing AMD order): exact to rounding, and faster than conjugate
// gradients to a tolerance near it (450-520 iterations for 50k unknowns).
void solveLaplacian(const std::vector<std::uint32_t>& offsets, const std::vector<std::uint32_t>& adjacency,
                    const std::vector<std::uint32_t>& unknownIndex, const std::vector<std::uint32_t>& unknowns,
                    const std::vector<glm::dvec2>& b, std::vector<glm::dvec2>& x) {
    const std::size_t n = unknowns.size();
    if (n == 0) return;
    using SparseMatrix = Eigen::SparseMatrix<double>;
    const auto index = [](std::size_t i) { return static_cast<Eigen::Index>(i); };
    // The lower triangle.
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(4 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t v = unknowns[i];
        entries.emplace_back(index(i), index(i), double(offsets[v + 1] - offsets[v]));
        for (std::uint32_t k = offsets[v]; k < offsets[v + 1]; ++k)
            if (const std::uint32_t j = unknownIndex[adjacency[k]]; j < i) entries.emplace_back(index(i), index(j), -1.0);
    }
    SparseMatrix matrix(index(n), index(n));
    matrix.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower> solver(matrix);
    if (solver.info() != Eigen::Success) return; // x stays 0: every triangle flat, and the cut refused
    Eigen::MatrixXd rhs(index(n), 2);
    for (std::size_t i = 0; i < n; ++i) rhs(index(i), 0) = b[i].x, rhs(index(i), 1) = b[i].y;
    const Eigen::MatrixXd solution = solver.solve(rhs);
    for (std::size_t i = 0; i < n; ++i) x[i] = {solution(index(i), 0), solution(index(i), 1)};
}

// Vertex adjacency (unique neighbours) in CSR form.
void vertexAdjacency(const std::vector<std::uint32_t>& tris, std::size_t vertices, std::vector<std::uint32_t>& offsets,
                     std::vector<std::uint32_t>& adjacency) {
    std::vector<std::uint64_t> edges;
    edges.reserve(tris.size() * 2);
    for (std::size_t t = 0; t < tris.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t u = tris[t + k], v = tris[t + (k + 1) % 3];
            edges.push_back(directedKey(u, v));
            edges.push_back(directedKey(v, u));
        }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    offsets.assign(vertices + 1, 0);
    adjacency.resize(edges.size());
    for (const std::uint64_t e : edges) ++offsets[(e >> 32) + 1];
    for (std::size_t v = 0; v < vertices; ++v) offsets[v + 1] += offsets[v];
    for (std::size_t i = 0; i < edges.size(); ++i) adjacency[i] = static_cast<std::uint32_t>(edges[i] & 0xffffffffu);
}

// Symmetric 3x3 eigen decomposition by Jacobi rotations: columns of `vectors`, eigenvalues descending.
void symmetricEigen(glm::dmat3 a, glm::dmat3& vectors, glm::dvec3& values) {
    glm::dmat3 v(1.0);
    for (int sweep = 0; sweep < 50; ++sweep) {
        const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        if (off < 1e-30) break;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (std::abs(a[p][q]) < 1e-300) continue;
                const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
                const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
                glm::dmat3 j(1.0);
                j[p][p] = c, j[q][q] = c, j[q][p] = s, j[p][q] = -s; // column-major: j[col][row]
                a = glm::transpose(j) * a * j;
                v = v * j;
            }
    }
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int x, int y) { return a[x][x] > a[y][y]; });
    for (int i = 0; i < 3; ++i) {
        values[i] = a[order[i]][order[i]];
        vectors[i] = v[order[i]];
    }
}

} // namespace

std::optional<GenusZeroMesh> makeGenusZero(const MeshData& mesh, std::string* whyNot) {
    auto refuse = [&](const std::string& why) -> std::optional<GenusZeroMesh> {
        if (whyNot) *whyNot = why;
        return std::nullopt;
    };
    GenusZeroMesh g;
    MeshData& m = g.mesh;
    m.source = mesh.source;
    m.normalsFromFile = mesh.normalsFromFile;
    const bool uv = mesh.texcoords.size() == mesh.positions.size() && !mesh.texcoords.empty();
    const bool rgb = mesh.colors.size() == mesh.positions.size() && !mesh.colors.empty();
    // 1. Used vertices of the triangles with three distinct corners.
    std::vector<std::uint32_t> remap(mesh.vertexCount(), none);
    for (std::size_t t = 0; t + 2 < mesh.triangles.size(); t += 3) {
        const std::uint32_t c[3] = {mesh.triangles[t], mesh.triangles[t + 1], mesh.triangles[t + 2]};
        if (c[0] == c[1] || c[1] == c[2] || c[2] == c[0]) {
            ++g.degenerateDropped;
            continue;
        }
        for (const std::uint32_t v : c) {
            if (remap[v] == none) {
                remap[v] = static_cast<std::uint32_t>(m.positions.size());
                m.positions.push_back(mesh.positions[v]);
                m.normals.push_back(mesh.normals[v]);
                if (uv) m.texcoords.push_back(mesh.texcoords[v]);
                if (rgb) m.colors.push_back(mesh.colors[v]);
            }
            m.triangles.push_back(remap[v]);
        }
    }
    if (m.triangles.empty()) return refuse("no triangles");
    if (const std::size_t pieces = pieceCount(m); pieces != 1) return refuse(std::to_string(pieces) + " pieces");

    // 2. Every edge of at most two triangles, running opposite ways: no directed edge twice.
    std::vector<std::uint64_t> directed(m.triangles.size());
    for (std::size_t c = 0; c < m.triangles.size(); ++c)
        directed[c] = directedKey(m.triangles[c], m.triangles[c - c % 3 + (c % 3 + 1) % 3]);
    std::sort(directed.begin(), directed.end());
    if (std::adjacent_find(directed.begin(), directed.end()) != directed.end())
        return refuse("inconsistent winding or a non-manifold edge");

    // 3. Split vertices where several fans meet: corners joined across interior edges form the fans.
    {
        const std::vector<std::uint32_t> across = neighbours(m.triangles);
        DisjointSets fans(m.triangles.size());
        for (std::uint32_t c = 0; c < m.triangles.size(); ++c) {
            const std::uint32_t t = across[c];
            if (t == none) continue;
            // Edge (u = corner c, v = next corner) is (v, u) in t: join u's corners and v's corners.
            const std::uint32_t u = m.triangles[c], next = c - c % 3 + (c % 3 + 1) % 3;
            for (int k = 0; k < 3; ++k) {
                if (m.triangles[3 * t + k] == u) fans.join(c, 3 * t + k);
                if (m.triangles[3 * t + k] == m.triangles[next]) fans.join(next, 3 * t + k);
            }
        }
        std::vector<std::uint32_t> fanOf(m.positions.size(), none);
        std::unordered_map<std::uint32_t, std::uint32_t> copyOfFan;
        for (std::uint32_t c = 0; c < m.triangles.size(); ++c) {
            const std::uint32_t v = m.triangles[c], fan = fans.find(c);
            if (fanOf[v] == none) fanOf[v] = fan;
            else if (fanOf[v] != fan) {
                auto it = copyOfFan.find(fan);
                if (it == copyOfFan.end()) {
                    it = copyOfFan.emplace(fan, appendBlend(m, {v}, {1.0f})).first;
                    ++g.pinchesSplit;
                }
                m.triangles[c] = it->second;
            }
        }
    }

    // Still one piece (the fills below join none): not when the split vertices held pieces together.
    if (pieceCount(m) != 1) return refuse("pieces that touch only at vertices");

    // 4. Close every hole by a fan around its centroid: boundary edge u -> v of a triangle, the hole runs v -> u.
    g.filled.assign(m.triangles.size() / 3, 0);
    {
        // The pinch copies changed some corners: the directed edges again.
        for (std::size_t c = 0; c < m.triangles.size(); ++c)
            directed[c] = directedKey(m.triangles[c], m.triangles[c - c % 3 + (c % 3 + 1) % 3]);
        std::sort(directed.begin(), directed.end());
        std::unordered_map<std::uint32_t, std::uint32_t> holeNext; // v -> u along the hole
        for (std::size_t c = 0; c < m.triangles.size(); ++c) {
            const std::uint32_t u = m.triangles[c], v = m.triangles[c - c % 3 + (c % 3 + 1) % 3];
            if (!std::binary_search(directed.begin(), directed.end(), directedKey(v, u))) {
                if (holeNext.count(v)) return refuse("a vertex on two holes");
                holeNext[v] = u;
            }
        }
        std::unordered_map<std::uint32_t, bool> done;
        std::vector<std::uint32_t> starts;
        for (const auto& [v, u] : holeNext) starts.push_back(v);
        std::sort(starts.begin(), starts.end()); // deterministic
        for (const std::uint32_t start : starts) {
            if (done.count(start)) continue;
            std::vector<std::uint32_t> loop;
            for (std::uint32_t v = start; !done.count(v);) {
                done[v] = true;
                loop.push_back(v);
                const auto it = holeNext.find(v);
                if (it == holeNext.end()) return refuse("an open boundary");
                v = it->second;
            }
            if (loop.size() < 3) return refuse("a degenerate hole");
            const std::uint32_t centre =
                appendBlend(m, loop, std::vector<float>(loop.size(), 1.0f / float(loop.size())));
            for (std::size_t i = 0; i < loop.size(); ++i) {
                m.triangles.insert(m.triangles.end(), {loop[i], loop[(i + 1) % loop.size()], centre});
                g.filled.push_back(1);
            }
            ++g.holesFilled;
        }
    }

    // Only small holes: a large one (an open sheet, a cup) would be a large part of the sphere that the other
    // mesh reaches only by closest points.
    {
        double real = 0.0, fill = 0.0;
        for (std::size_t t = 0; t < m.triangles.size() / 3; ++t) {
            const glm::dvec3 p0 = m.positions[m.triangles[3 * t]], p1 = m.positions[m.triangles[3 * t + 1]],
                             p2 = m.positions[m.triangles[3 * t + 2]];
            (g.filled[t] ? fill : real) += 0.5 * glm::length(glm::cross(p1 - p0, p2 - p0));
        }
        g.filledArea = real > 0.0 ? fill / real : 0.0;
        if (g.filledArea > maxFilledArea)
            return refuse("holes of " + std::to_string(int(std::lround(100.0 * g.filledArea))) +
                          " % of its area to fill");
    }

    // 5. V - E + F = 2.
    std::vector<std::uint64_t> edges;
    for (std::size_t c = 0; c < m.triangles.size(); ++c)
        edges.push_back(edgeKey(m.triangles[c], m.triangles[c - c % 3 + (c % 3 + 1) % 3]));
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    const long euler = long(m.positions.size()) - long(edges.size()) + long(m.triangles.size() / 3);
    if (euler != 2) return refuse("genus " + std::to_string((2 - euler) / 2));
    m.edges.clear();
    for (const std::uint64_t e : edges)
        m.edges.push_back({static_cast<std::uint32_t>(e >> 32), static_cast<std::uint32_t>(e & 0xffffffffu)});
    return g;
}

std::size_t flippedTriangles(const std::vector<std::uint32_t>& tris, const std::vector<glm::dvec3>& s) {
    std::size_t n = 0;
    for (std::size_t t = 0; t + 2 < tris.size(); t += 3) n += !(det(s[tris[t]], s[tris[t + 1]], s[tris[t + 2]]) > 0.0);
    return n;
}

std::size_t offSphere(const std::vector<glm::dvec3>& s) {
    std::size_t n = 0;
    for (const auto& p : s) n += !(std::abs(glm::length(p) - 1.0) < 1e-9);
    return n;
}

namespace {

// One try of embedOnSphere with the disc grown from the triangle whose centroid is lowest along `axis` (0..5:
// -x, +x, -y, +y, -z, +z).
std::optional<SphereEmbedding> embedFrom(GenusZeroMesh& g, int axis, std::string* whyNot) {
    MeshData& m = g.mesh;
    const std::size_t triangleCount = m.triangles.size() / 3;
    // 1. Grow a disc from a seed, triangle by triangle, nearest first (by distance between centroids across
    // edges), keeping it a disc, until it holds half the triangles.
    std::vector<std::uint8_t> side(triangleCount, 1);
    {
        const std::vector<std::uint32_t> across = neighbours(m.triangles);
        if (std::find(across.begin(), across.end(), none) != across.end()) {
            if (whyNot) *whyNot = "not closed";
            return std::nullopt;
        }
        std::vector<glm::vec3> centroid(triangleCount);
        std::uint32_t seed = 0;
        for (std::uint32_t t = 0; t < triangleCount; ++t) {
            centroid[t] = (m.positions[m.triangles[3 * t]] + m.positions[m.triangles[3 * t + 1]] +
                           m.positions[m.triangles[3 * t + 2]]) / 3.0f;
            const float sign = axis % 2 == 0 ? 1.0f : -1.0f;
            if (sign * centroid[t][axis / 2] < sign * centroid[seed][axis / 2]) seed = t;
        }
        std::vector<std::uint32_t> vertexUses(m.positions.size(), 0); // region triangles at each vertex
        std::vector<float> dist(triangleCount, std::numeric_limits<float>::infinity());
        using Entry = std::pair<float, std::uint32_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
        std::size_t size = 0;
        auto shared = [&](std::uint32_t t) {
            int k = 0;
            for (int i = 0; i < 3; ++i) k += side[across[3 * t + i]] == 0;
            return k;
        };
        auto add = [&](std::uint32_t t) {
            side[t] = 0;
            ++size;
            for (int k = 0; k < 3; ++k) ++vertexUses[m.triangles[3 * t + k]];
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t n = across[3 * t + k];
                if (side[n] == 0) continue;
                const float d = dist[t] + glm::length(centroid[n] - centroid[t]);
                dist[n] = std::min(dist[n], d);
                // Notches first: a triangle with two edges on the rim fills in, keeping the rim short.
                queue.push({shared(n) == 2 ? -1.0f : d, n});
            }
        };
        // Whether adding t keeps the region a disc: it shares one edge and brings a new corner, or two edges (it
        // closes the notch at the corner between them, whose last triangle it is).
        auto addable = [&](std::uint32_t t) {
            const int k = shared(t);
            if (k == 2) return true;
            if (k != 1) return false;
            int e = 0;
            while (side[across[3 * t + e]] != 0) ++e;
            return vertexUses[m.triangles[3 * t + (e + 2) % 3]] == 0;
        };
        dist[seed] = 0.0f;
        add(seed);
        while (!queue.empty() && 2 * size < triangleCount) {
            const std::uint32_t t = queue.top().second;
            queue.pop();
            if (side[t] != 0 && addable(t)) add(t);
        }
        // Smooth the rim: fill every notch, drop every tooth (a region triangle with one region neighbour whose
        // third corner is in no other region triangle), until there is neither.
        for (bool changed = true; changed;) {
            changed = false;
            for (std::uint32_t t = 0; t < triangleCount; ++t) {
                // Within 40..60 % of the triangles, so that neither side shrinks to a few triangles whose
                // corners all lie on the rim (a tetrahedron's last triangle would lie flat on the equator).
                if (side[t] != 0 && shared(t) == 2 && 5 * (size + 1) <= 3 * triangleCount) add(t), changed = true;
                else if (side[t] == 0 && 5 * (size - 1) >= 2 * triangleCount && shared(t) == 1) {
                    int e = 0;
                    while (side[across[3 * t + e]] != 0) ++e;
                    if (vertexUses[m.triangles[3 * t + (e + 2) % 3]] != 1) continue;
                    side[t] = 1;
                    --size;
                    for (int k = 0; k < 3; ++k) --vertexUses[m.triangles[3 * t + k]];
                    changed = true;
                }
            }
        }
        if (4 * size < triangleCount) {
            if (whyNot) *whyNot = "the cut into two discs failed";
            return std::nullopt;
        }
    }

    // 2. The cycle between the sides; split the edges that join two cycle vertices across a side.
    auto rimAndChords = [&](std::vector<std::uint8_t>& onRim, std::vector<std::uint64_t>& chords,
                            std::unordered_map<std::uint32_t, std::uint32_t>& rimNext) {
        const std::vector<std::uint32_t> across = neighbours(m.triangles);
        onRim.assign(m.positions.size(), 0);
        rimNext.clear();
        chords.clear();
        for (std::uint32_t c = 0; c < m.triangles.size(); ++c) {
            if (side[c / 3] != 0 || side[across[c]] == 0) continue;
            const std::uint32_t u = m.triangles[c], v = m.triangles[c - c % 3 + (c % 3 + 1) % 3];
            onRim[u] = onRim[v] = 1;
            rimNext[u] = v;
        }
        for (std::uint32_t c = 0; c < m.triangles.size(); ++c) {
            if (side[c / 3] != side[across[c]]) continue;
            const std::uint32_t u = m.triangles[c], v = m.triangles[c - c % 3 + (c % 3 + 1) % 3];
            if (u < v && onRim[u] && onRim[v]) chords.push_back(edgeKey(u, v));
        }
    };
    std::vector<std::uint8_t> onRim;
    std::vector<std::uint64_t> chords;
    std::unordered_map<std::uint32_t, std::uint32_t> rimNext;
    rimAndChords(onRim, chords, rimNext);
    if (!chords.empty()) {
        splitEdges(m, chords, {&side, &g.filled});
        rimAndChords(onRim, chords, rimNext);
    }
    // The cycle in order, counter-clockwise around side 0 seen from outside.
    std::vector<std::uint32_t> cycle;
    if (rimNext.size() < 3) {
        if (whyNot) *whyNot = "the cut into two discs failed";
        return std::nullopt;
    }
    {
        std::uint32_t start = none; // the lowest-numbered, so that the result never depends on hashing
        for (const auto& [v, next] : rimNext) start = std::min(start, v);
        std::uint32_t v = start;
        do {
            cycle.push_back(v);
            v = rimNext.at(v);
        } while (v != start && cycle.size() <= rimNext.size());
        if (cycle.size() != rimNext.size()) {
            if (whyNot) *whyNot = "the cut is not one cycle";
            return std::nullopt;
        }
    }

    // 3. Tutte embedding of both discs at once: cycle on the unit circle by arc length, the rest by one sparse solve.
    const std::size_t n = m.positions.size();
    std::vector<glm::dvec2> plane(n, glm::dvec2(0.0));
    {
        double total = 0.0;
        std::vector<double> at(cycle.size());
        for (std::size_t i = 0; i < cycle.size(); ++i) {
            at[i] = total;
            total += glm::length(glm::dvec3(m.positions[cycle[(i + 1) % cycle.size()]]) -
                                 glm::dvec3(m.positions[cycle[i]]));
        }
        for (std::size_t i = 0; i < cycle.size(); ++i) {
            const double angle = 2.0 * M_PI * (total > 0 ? at[i] / total : double(i) / double(cycle.size()));
            plane[cycle[i]] = {std::cos(angle), std::sin(angle)};
        }
    }
    std::vector<std::uint32_t> offsets, adjacency;
    vertexAdjacency(m.triangles, n, offsets, adjacency);
    std::vector<std::uint32_t> unknownIndex(n, none), unknowns;
    for (std::uint32_t v = 0; v < n; ++v)
        if (!onRim[v]) {
            unknownIndex[v] = static_cast<std::uint32_t>(unknowns.size());
            unknowns.push_back(v);
        }
    {
        std::vector<glm::dvec2> b(unknowns.size(), glm::dvec2(0.0)), x(unknowns.size(), glm::dvec2(0.0));
        for (std::size_t i = 0; i < unknowns.size(); ++i)
            for (std::uint32_t k = offsets[unknowns[i]]; k < offsets[unknowns[i] + 1]; ++k)
                if (onRim[adjacency[k]]) b[i] += plane[adjacency[k]];
        solveLaplacian(offsets, adjacency, unknownIndex, unknowns, b, x);
        for (std::size_t i = 0; i < unknowns.size(); ++i) plane[unknowns[i]] = x[i];
    }

    // 4. Onto the hemispheres: side 0 north, side 1 (mirrored in the plane, since its rim runs the other way) south.
    std::vector<std::uint8_t> vertexSide(n, 0);
    for (std::size_t t = 0; t < m.triangles.size() / 3; ++t)
        for (int k = 0; k < 3; ++k) vertexSide[m.triangles[3 * t + k]] = side[t];
    SphereEmbedding out;
    out.points.resize(n);
    for (std::size_t v = 0; v < n; ++v) {
        const glm::dvec2 p = plane[v];
        const double r2 = glm::dot(p, p);
        const double z = onRim[v] ? 0.0 : (1.0 - r2) / (1.0 + r2);
        out.points[v] = glm::normalize(glm::dvec3(2.0 * p.x / (1.0 + r2), 2.0 * p.y / (1.0 + r2),
                                                  vertexSide[v] == 0 || onRim[v] ? z : -z));
    }

    // 5. Repair: move the vertices of flipped triangles (and of those too small to locate, smallestDet), and their
    // neighbours, towards the normalised average of their own neighbours where that flips nothing more.
    std::vector<std::uint32_t> triOffsets(n + 1, 0), vertexTris(m.triangles.size());
    for (const std::uint32_t v : m.triangles) ++triOffsets[v + 1];
    for (std::size_t v = 0; v < n; ++v) triOffsets[v + 1] += triOffsets[v];
    {
        std::vector<std::uint32_t> fill(triOffsets.begin(), triOffsets.end() - 1);
        for (std::uint32_t c = 0; c < m.triangles.size(); ++c) vertexTris[fill[m.triangles[c]]++] = c / 3;
    }
    auto& s = out.points;
    auto badAround = [&](std::uint32_t v) {
        int bad = 0;
        for (std::uint32_t k = triOffsets[v]; k < triOffsets[v + 1]; ++k) {
            const std::uint32_t t = vertexTris[k];
            bad += !(det(s[m.triangles[3 * t]], s[m.triangles[3 * t + 1]], s[m.triangles[3 * t + 2]]) > smallestDet);
        }
        return bad;
    };
    auto relax = [&](std::uint32_t v, double step) {
        glm::dvec3 avg(0.0);
        for (std::uint32_t k = offsets[v]; k < offsets[v + 1]; ++k) avg += s[adjacency[k]];
        if (!(glm::length(avg) > 1e-300)) return false;
        const glm::dvec3 old = s[v];
        const int before = badAround(v);
        s[v] = glm::normalize(old + step * (glm::normalize(avg) - old));
        if (badAround(v) > before || (before == 0 && badAround(v) > 0)) {
            s[v] = old;
            return false;
        }
        return true;
    };
    // Rounds of sweeps in vertex order over the vertices of flipped triangles, as a sweep over every vertex would
    // act (on those only), without looking at every vertex: the flipped triangles are kept up to date as vertices
    // move, and a vertex that a move leaves beside a flipped triangle is queued if the sweep has not passed it.
    auto isFlipped = [&](std::uint32_t t) {
        return !(det(s[m.triangles[3 * std::size_t(t)]], s[m.triangles[3 * std::size_t(t) + 1]],
                     s[m.triangles[3 * std::size_t(t) + 2]]) > smallestDet);
    };
    const std::size_t repairTriangles = m.triangles.size() / 3; // after the cut's splits
    std::vector<std::uint8_t> flippedNow(repairTriangles, 0);
    std::size_t flipped = 0;
    for (std::uint32_t t = 0; t < repairTriangles; ++t) flipped += flippedNow[t] = isFlipped(t);
    const std::size_t flippedAtFirst = flipped;
    std::priority_queue<std::uint32_t, std::vector<std::uint32_t>, std::greater<>> sweep;
    std::vector<int> queuedIn(n, -1);
    for (int round = 0; round < 200 && flipped > 0; ++round) {
        std::uint32_t cursor = 0;
        auto queue = [&](std::uint32_t v) {
            if (queuedIn[v] != round) queuedIn[v] = round, sweep.push(v);
        };
        auto move = [&](std::uint32_t v) {
            if (!relax(v, 1.0)) return;
            for (std::uint32_t k = triOffsets[v]; k < triOffsets[v + 1]; ++k) {
                const std::uint32_t t = vertexTris[k];
                const std::uint8_t now = isFlipped(t);
                flipped += now, flipped -= flippedNow[t];
                flippedNow[t] = now;
                if (now)
                    for (int c = 0; c < 3; ++c)
                        if (m.triangles[3 * std::size_t(t) + c] > cursor) queue(m.triangles[3 * std::size_t(t) + c]);
            }
        };
        for (std::uint32_t t = 0; t < repairTriangles; ++t)
            if (flippedNow[t])
                for (int c = 0; c < 3; ++c) queue(m.triangles[3 * std::size_t(t) + c]);
        while (!sweep.empty()) {
            const std::uint32_t v = cursor = sweep.top();
            sweep.pop();
            if (badAround(v) == 0) continue;
            move(v);
            for (std::uint32_t k = offsets[v]; k < offsets[v + 1]; ++k) move(adjacency[k]);
        }
    }
    out.repairedFlips = flippedAtFirst > flipped ? flippedAtFirst - flipped : 0;
    if (flipped > 0) {
        if (whyNot) *whyNot = std::to_string(flipped) + " triangles flipped (or too small to locate) on the sphere";
        return std::nullopt;
    }
    return out;
}

} // namespace

std::optional<SphereEmbedding> embedOnSphere(GenusZeroMesh& g, std::string* whyNot) {
    // Two Tutte discs, cut from the six extremes of the bounding box in turn: fast, and what the morphs of the test
    // pairs were measured with. Where a cut needed flipped triangles repaired, or every cut leaves some flipped
    // (thin parts: a sword, a shaft, whose triangles come out nearly degenerate on the sphere), the stretch-reduced
    // Tutte map of the whole surface (conformal_sphere.h), which is one-to-one at every step.
    std::string cutWhy;
    std::optional<std::pair<GenusZeroMesh, SphereEmbedding>> repaired;
    for (int axis : {2, 3, 0, 1, 4, 5}) {
        GenusZeroMesh copy = g;
        if (std::optional<SphereEmbedding> e = embedFrom(copy, axis, &cutWhy)) {
            e->cut = true;
            if (e->repairedFlips == 0) {
                g = std::move(copy);
                return e;
            }
            repaired.emplace(std::move(copy), std::move(*e));
            break;
        }
    }
    std::string why;
    SphereMapStats stats;
    std::optional<std::vector<glm::dvec3>> points = mapOntoSphere(g.mesh.positions, g.mesh.triangles, &why, &stats);
    if (points) {
        SphereEmbedding e;
        e.points = std::move(*points);
        e.repairedFlips = stats.repairedFlips;
        e.stretch = stats.stretch;
        return e;
    }
    if (repaired) {
        g = std::move(repaired->first);
        return std::move(repaired->second);
    }
    if (whyNot) *whyNot = why + " (and cut into two discs: " + cutWhy + ")";
    return std::nullopt;
}

glm::dmat3 alignEmbeddings(const GenusZeroMesh& a, const std::vector<glm::dvec3>& sa, const GenusZeroMesh& b,
                           const std::vector<glm::dvec3>& sb) {
    // Correlation sum over vertices of area * position * sphereᵀ, positions about the area centroid.
    auto correlation = [](const GenusZeroMesh& g, const std::vector<glm::dvec3>& s) {
        const MeshData& m = g.mesh;
        std::vector<double> area(m.positions.size(), 0.0);
        for (std::size_t t = 0; t < m.triangles.size() / 3; ++t) {
            if (g.filled[t]) continue;
            const glm::dvec3 p0 = m.positions[m.triangles[3 * t]], p1 = m.positions[m.triangles[3 * t + 1]],
                             p2 = m.positions[m.triangles[3 * t + 2]];
            const double third = glm::length(glm::cross(p1 - p0, p2 - p0)) / 6.0;
            for (int k = 0; k < 3; ++k) area[m.triangles[3 * t + k]] += third;
        }
        glm::dvec3 centre(0.0);
        double total = 0.0;
        for (std::size_t v = 0; v < area.size(); ++v) {
            centre += area[v] * glm::dvec3(m.positions[v]);
            total += area[v];
        }
        centre /= std::max(total, 1e-300);
        glm::dmat3 c(0.0);
        for (std::size_t v = 0; v < area.size(); ++v)
            c += area[v] * glm::outerProduct(glm::dvec3(m.positions[v]) - centre, s[v]);
        return c; // c[col][row]: row = position axis, col = sphere axis
    };
    const glm::dmat3 ma = correlation(a, sa), mb = correlation(b, sb);
    // Minimise |ma - mb Rᵀ|: maximise tr(Rᵀ K), K = maᵀ mb; R = U diag(1, 1, ±1) Vᵀ from K = U S Vᵀ.
    const glm::dmat3 k = glm::transpose(ma) * mb;
    glm::dmat3 v;
    glm::dvec3 values;
    symmetricEigen(glm::transpose(k) * k, v, values);
    glm::dmat3 u;
    for (int i = 0; i < 2; ++i) {
        const glm::dvec3 kv = k * v[i];
        const double len = glm::length(kv);
        u[i] = len > 1e-300 ? kv / len : glm::dvec3(i == 0, i == 1, 0);
    }
    u[1] = glm::normalize(u[1] - glm::dot(u[1], u[0]) * u[0]);
    u[2] = glm::cross(u[0], u[1]);
    v[2] = glm::cross(v[0], v[1]);
    // k v2 should be along u2 with a non-negative singular value; if not, the best rotation flips the last axis,
    // which with u2 = u0 x u1 and v2 = v0 x v1 is exactly R = U Vᵀ (det +1).
    return u * glm::transpose(v);
}

namespace {

// The cell of a cube map of n x n cells per face that holds direction s.
std::uint32_t cubeCell(const glm::dvec3& s, std::uint32_t n) {
    const glm::dvec3 m = glm::abs(s);
    const int axis = m.x >= m.y && m.x >= m.z ? 0 : m.y >= m.z ? 1 : 2;
    const double major = m[axis] > 0.0 ? m[axis] : 1.0;
    const double u = s[(axis + 1) % 3] / major, v = s[(axis + 2) % 3] / major;
    auto index = [&](double x) {
        return std::min<std::uint32_t>(n - 1, static_cast<std::uint32_t>(std::max(0.0, (x + 1.0) * 0.5 * n)));
    };
    const std::uint32_t face = 2 * axis + (s[axis] < 0.0);
    return (face * n + index(u)) * n + index(v);
}

} // namespace

SphereLocator::SphereLocator(const std::vector<std::uint32_t>& triangles, const std::vector<glm::dvec3>& sphere)
    : triangles_(triangles), sphere_(sphere), neighbour_(neighbours(triangles)),
      bvh_([&] {
          std::vector<glm::vec3> f(sphere.begin(), sphere.end());
          return TriangleBvh(f, triangles);
      }()) {
    // A start for the walk per cube-map cell, about two triangles a cell: the last triangle whose centroid falls
    // in it, or for an empty cell the chord triangle nearest to the cell's centre.
    const std::size_t count = triangles.size() / 3;
    cells_ = static_cast<std::uint32_t>(std::clamp(std::sqrt(double(count) / 12.0), 4.0, 256.0));
    cellStart_.assign(6 * std::size_t(cells_) * cells_, none);
    for (std::uint32_t t = 0; t < count; ++t)
        cellStart_[cubeCell(sphere[triangles[3 * t]] + sphere[triangles[3 * t + 1]] + sphere[triangles[3 * t + 2]],
                            cells_)] = t;
    for (std::uint32_t c = 0; c < cellStart_.size(); ++c) {
        if (cellStart_[c] != none) continue;
        const std::uint32_t face = c / (cells_ * cells_), i = c / cells_ % cells_, j = c % cells_;
        glm::dvec3 d(0.0);
        d[face / 2] = face % 2 ? -1.0 : 1.0;
        d[(face / 2 + 1) % 3] = (i + 0.5) / cells_ * 2.0 - 1.0;
        d[(face / 2 + 2) % 3] = (j + 0.5) / cells_ * 2.0 - 1.0;
        const std::uint32_t t = bvh_.closest(glm::vec3(glm::normalize(d))).triangle;
        cellStart_[c] = t == SurfaceHit::none ? 0 : t;
    }
}

SphereLocator::Hit SphereLocator::locate(const glm::dvec3& direction) const {
    const glm::dvec3 s = glm::normalize(direction);
    const std::size_t count = triangles_.size() / 3;
    auto weights = [&](std::uint32_t tri) {
        const glm::dvec3 &a = sphere_[triangles_[3 * tri]], &b = sphere_[triangles_[3 * tri + 1]],
                         &c = sphere_[triangles_[3 * tri + 2]];
        return glm::dvec3(det(s, b, c), det(s, c, a), det(s, a, b));
    };
    auto hit = [&](std::uint32_t tri, glm::dvec3 w) {
        w = glm::max(w, glm::dvec3(0.0));
        const double sum = w.x + w.y + w.z;
        return Hit{tri, sum > 0 ? w / sum : glm::dvec3(1.0 / 3.0)};
    };
    // Walk towards s across the edge it lies most beyond: from the cube map's start for its cell, then (should
    // that wander) from the nearest chord triangle, then exhaustively.
    auto walk = [&](std::uint32_t t, std::size_t steps, Hit& out) {
        for (std::size_t step = 0; step < steps && t != none; ++step) {
            const glm::dvec3 w = weights(t);
            int worst = -1;
            double most = -walkTolerance;
            if (w.x < most) worst = 1, most = w.x; // opposite corner 0: edge (1, 2)
            if (w.y < most) worst = 2, most = w.y; // edge (2, 0)
            if (w.z < most) worst = 0, most = w.z; // edge (0, 1)
            if (worst < 0) {
                out = hit(t, w);
                return true;
            }
            t = neighbour_[3 * t + worst];
        }
        return false;
    };
    Hit out;
    if (walk(cellStart_[cubeCell(s, cells_)], 256, out)) return out;
    const std::uint32_t nearest = bvh_.closest(glm::vec3(s)).triangle;
    if (nearest != SurfaceHit::none && walk(nearest, 64, out)) return out;
    // The triangle with the largest smallest weight.
    std::uint32_t best = 0;
    double bestMin = -std::numeric_limits<double>::infinity();
    for (std::uint32_t tri = 0; tri < count; ++tri) {
        const glm::dvec3 w = weights(tri);
        if (!(w.x + w.y + w.z > 0.0)) continue;
        const double lowest = std::min({w.x, w.y, w.z}) / std::max(1e-300, w.x + w.y + w.z);
        if (lowest > bestMin) bestMin = lowest, best = tri;
    }
    return hit(best, weights(best));
}

} // namespace vkmorph
