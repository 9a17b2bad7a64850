#include "mesh/triangulate.h"

#include <algorithm>
#include <cstddef>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace vkmorph {
namespace {

using Index = std::uint32_t;

// Drops consecutive repeats (also across the wrap) and collapses a polygon that walks the same loop k times
// (box_longline.obj has `f 1 2 3 4 1 2 3 4 ...`) to that loop.
std::vector<Index> simplify(std::span<const Index> polygon) {
    std::vector<Index> loop;
    loop.reserve(polygon.size());
    for (Index i : polygon)
        if (loop.empty() || loop.back() != i) loop.push_back(i);
    while (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();

    const std::size_t n = loop.size();
    for (std::size_t period = 1; period <= n / 2; ++period) {
        if (n % period != 0) continue;
        bool repeats = true;
        for (std::size_t i = period; i < n && repeats; ++i) repeats = loop[i] == loop[i - period];
        if (repeats) {
            loop.resize(period);
            break;
        }
    }
    return loop;
}

double orient(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// The polygon in 2D: the two coordinates other than the Newell normal's largest, ordered so that the polygon's
// own winding is counter-clockwise (positive area). Empty when the polygon has no area to speak of.
std::vector<glm::dvec2> project(const std::vector<glm::vec3>& positions, const std::vector<Index>& loop,
                                double& scale) {
    glm::dvec3 normal(0.0);
    glm::dvec3 lo(positions[loop[0]]), hi(lo);
    for (std::size_t i = 0; i < loop.size(); ++i) {
        const glm::dvec3 p(positions[loop[i]]);
        const glm::dvec3 q(positions[loop[(i + 1) % loop.size()]]);
        normal += glm::dvec3((p.y - q.y) * (p.z + q.z), (p.z - q.z) * (p.x + q.x), (p.x - q.x) * (p.y + q.y));
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    scale = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    const double len = glm::length(normal);
    if (!(len > 1e-12 * scale * scale)) return {};

    const glm::dvec3 a = glm::abs(normal);
    int drop = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
    int u = (drop + 1) % 3, v = (drop + 2) % 3; // (y,z), (z,x) or (x,y): right-handed about the dropped axis
    if (normal[drop] < 0.0) std::swap(u, v);

    std::vector<glm::dvec2> pts(loop.size());
    for (std::size_t i = 0; i < loop.size(); ++i) {
        const glm::vec3& p = positions[loop[i]];
        pts[i] = glm::dvec2(p[u], p[v]);
    }
    return pts;
}

void emit(std::vector<Index>& out, Index a, Index b, Index c) {
    out.push_back(a);
    out.push_back(b);
    out.push_back(c);
}

void fan(const std::vector<Index>& loop, std::vector<Index>& out) {
    for (std::size_t i = 1; i + 1 < loop.size(); ++i) emit(out, loop[0], loop[i], loop[i + 1]);
}

// A concave quad has one reflex corner; the diagonal from that corner is the one that stays inside.
void splitQuad(const std::vector<Index>& loop, const std::vector<glm::dvec2>& p, double eps,
               std::vector<Index>& out) {
    const bool diagonal02 = orient(p[0], p[1], p[2]) > eps && orient(p[0], p[2], p[3]) > eps;
    const bool diagonal13 = orient(p[1], p[2], p[3]) > eps && orient(p[1], p[3], p[0]) > eps;
    if (diagonal02 || !diagonal13) {
        emit(out, loop[0], loop[1], loop[2]);
        emit(out, loop[0], loop[2], loop[3]);
    } else {
        emit(out, loop[1], loop[2], loop[3]);
        emit(out, loop[1], loop[3], loop[0]);
    }
}

// Ear clipping tests every remaining vertex against each candidate ear: O(n^2) for a convex polygon, more for
// degenerate ones, so a single face of 10^5 vertices would take minutes. The work per polygon is bounded by this
// many vertex tests per vertex, which is exact clipping for any convex polygon of up to 2 * kWorkPerVertex vertices
// and for the far smaller faces real files have; past it, the rest of the polygon is fanned (right when that rest
// is convex, and never losing area), so that loading stays linear in the size of the file.
constexpr std::size_t kWorkPerVertex = 1024;

class EarClipper {
public:
    EarClipper(const std::vector<Index>& loop, const std::vector<glm::dvec2>& pts, double eps)
        : loop_(loop), pts_(pts), eps_(eps), prev_(loop.size()), next_(loop.size()),
          budget_(kWorkPerVertex * loop.size()) {
        const std::size_t n = loop.size();
        for (std::size_t i = 0; i < n; ++i) {
            prev_[i] = (i + n - 1) % n;
            next_[i] = (i + 1) % n;
        }
    }

    void run(std::vector<Index>& out) {
        std::size_t remaining = loop_.size();
        std::size_t i = 0, misses = 0;
        bool strict = true;
        while (remaining > 3) {
            if (work_ > budget_) {
                fanRest(i, out);
                return;
            }
            if (isEar(i, strict)) {
                emit(out, loop_[prev_[i]], loop_[i], loop_[next_[i]]);
                const std::size_t p = prev_[i], q = next_[i];
                next_[p] = q;
                prev_[q] = p;
                --remaining;
                i = p; // the previous corner may have just become an ear
                misses = 0;
                strict = true;
                continue;
            }
            i = next_[i];
            if (++misses < remaining) continue;
            // A whole round without an ear: only degenerate input gets here. Allow vertices on the ear's
            // boundary once, then give up and fan what is left so that no area goes missing.
            if (!strict) {
                fanRest(i, out);
                return;
            }
            strict = false;
            misses = 0;
        }
        emit(out, loop_[prev_[i]], loop_[i], loop_[next_[i]]);
    }

private:
    void fanRest(std::size_t i, std::vector<Index>& out) const {
        for (std::size_t j = next_[i]; next_[j] != i; j = next_[j]) emit(out, loop_[i], loop_[j], loop_[next_[j]]);
    }

    // Convex, and no other remaining vertex inside (strict: nor on the boundary). Vertices at the same place as a
    // corner are not in the way: they are the same point reached twice (e.g. a seam to an inner loop).
    bool isEar(std::size_t i, bool strict) {
        const std::size_t ia = prev_[i], ic = next_[i];
        const glm::dvec2 &a = pts_[ia], &b = pts_[i], &c = pts_[ic];
        if (orient(a, b, c) <= eps_) return false;
        const double limit = strict ? -eps_ : eps_;
        for (std::size_t j = next_[ic]; j != ia; j = next_[j]) {
            ++work_;
            const glm::dvec2& p = pts_[j];
            if (p == a || p == b || p == c) continue;
            if (orient(a, b, p) >= limit && orient(b, c, p) >= limit && orient(c, a, p) >= limit) return false;
        }
        return true;
    }

    const std::vector<Index>& loop_;
    const std::vector<glm::dvec2>& pts_;
    double eps_;
    std::vector<std::size_t> prev_, next_;
    std::size_t budget_, work_ = 0;
};

} // namespace

void triangulatePolygon(const std::vector<glm::vec3>& positions, std::span<const Index> polygon,
                        std::vector<Index>& out) {
    // Most faces are triangles: no allocation for those.
    if (polygon.size() == 3) {
        if (polygon[0] != polygon[1] && polygon[1] != polygon[2] && polygon[2] != polygon[0])
            emit(out, polygon[0], polygon[1], polygon[2]);
        return;
    }
    if (polygon.size() < 3) return;

    const std::vector<Index> loop = simplify(polygon);
    if (loop.size() < 3) return;
    if (loop.size() == 3) {
        emit(out, loop[0], loop[1], loop[2]);
        return;
    }

    double scale = 0.0;
    const std::vector<glm::dvec2> pts = project(positions, loop, scale);
    if (pts.empty()) {
        fan(loop, out); // no area, so any split is as good as another
        return;
    }
    const double eps = 1e-12 * scale * scale;
    if (loop.size() == 4) {
        splitQuad(loop, pts, eps, out);
        return;
    }
    EarClipper(loop, pts, eps).run(out);
}

} // namespace vkmorph
