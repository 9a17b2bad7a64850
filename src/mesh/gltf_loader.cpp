// The one translation unit that includes tinygltf (its header is about 8,000 lines; the implementation is
// Debian's shared libtinygltf, so no TINYGLTF_IMPLEMENTATION here).
#include "mesh/gltf_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <tiny_gltf.h>

#include "core/error.h"
#include "mesh/obj_text.h"
#include "mesh/polygon_mesh.h"

namespace vkmorph {
namespace {

namespace fs = std::filesystem;

// The most vertices (and triangle corners) a scene may place: instancing the same accessor under many nodes
// multiplies what the file holds, so this bounds the memory, not the file size.
constexpr std::size_t kMaxSceneVertices = std::size_t{1} << 26;
constexpr std::size_t kMaxSceneCorners = std::size_t{3} << 26;
constexpr std::size_t kMaxNodeDepth = 1024;

struct Reader {
    const tinygltf::Model& model;
    const std::string& source;

    Error error(const std::string& problem) const { return inputError(source, 0, problem); }

    // Component values of accessor `index` as doubles, `components` per element (the accessor's type must have
    // that many). Integer components are normalized where the accessor says so. Sparse accessors applied.
    std::vector<double> read(int index, const char* what, std::initializer_list<int> components) const {
        if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
            throw error(std::string(what) + ": accessor " + std::to_string(index) + " does not exist");
        const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
        const std::string name = std::string(what) + " (accessor " + std::to_string(index) + ")";
        const int n = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
        if (std::find(components.begin(), components.end(), n) == components.end())
            throw error(name + ": the accessor's type has " + std::to_string(n) + " components, not what " + what +
                        " needs");
        const int size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
        if (size <= 0 || a.componentType == TINYGLTF_COMPONENT_TYPE_DOUBLE)
            throw error(name + ": unknown component type " + std::to_string(a.componentType));
        if (a.count == 0) throw error(name + ": count is 0");
        std::vector<double> out;
        if (a.bufferView >= 0) {
            const std::span<const unsigned char> view = viewBytes(a.bufferView, name);
            const std::uint64_t elementBytes = std::uint64_t(n) * std::uint64_t(size);
            std::uint64_t stride = elementBytes;
            const tinygltf::BufferView& bv = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
            if (bv.byteStride != 0) {
                if (bv.byteStride < elementBytes || bv.byteStride % std::uint64_t(size) != 0 || bv.byteStride > 252)
                    throw error(name + ": byteStride " + std::to_string(bv.byteStride) + " does not fit its elements");
                stride = bv.byteStride;
            }
            if (a.byteOffset % std::size_t(size) != 0) throw error(name + ": byteOffset is not a multiple of its component size");
            if (a.count > view.size() || a.byteOffset > view.size() ||
                a.byteOffset + stride * (a.count - 1) + elementBytes > view.size())
                throw error(name + ": " + std::to_string(a.count) + " elements from byte " + std::to_string(a.byteOffset) +
                            " reach beyond its buffer view (" + std::to_string(view.size()) + " bytes)");
            out.resize(a.count * std::size_t(n));
            for (std::size_t i = 0; i < a.count; ++i)
                for (int c = 0; c < n; ++c)
                    out[i * std::size_t(n) + std::size_t(c)] =
                        component(view.data() + a.byteOffset + i * stride + std::size_t(c * size), a.componentType,
                                  a.normalized, name);
        } else {
            if (!a.sparse.isSparse) throw error(name + ": no bufferView and not sparse");
            if (a.count > kMaxSceneVertices) throw error(name + ": " + std::to_string(a.count) + " elements, too many");
            out.assign(a.count * std::size_t(n), 0.0);
        }
        if (a.sparse.isSparse) applySparse(a, n, size, out, name);
        return out;
    }

    std::span<const unsigned char> viewBytes(int index, const std::string& name) const {
        if (index < 0 || static_cast<std::size_t>(index) >= model.bufferViews.size())
            throw error(name + ": buffer view " + std::to_string(index) + " does not exist");
        const tinygltf::BufferView& bv = model.bufferViews[static_cast<std::size_t>(index)];
        if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= model.buffers.size())
            throw error(name + ": buffer view " + std::to_string(index) + " names buffer " + std::to_string(bv.buffer) +
                        ", which does not exist");
        const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(bv.buffer)].data;
        if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
            throw error(name + ": buffer view " + std::to_string(index) + " (bytes " + std::to_string(bv.byteOffset) +
                        " to " + std::to_string(bv.byteOffset + bv.byteLength) + ") reaches beyond buffer " +
                        std::to_string(bv.buffer) + " (" + std::to_string(data.size()) + " bytes)");
        return {data.data() + bv.byteOffset, bv.byteLength};
    }

    double component(const unsigned char* p, int type, bool normalized, const std::string& name) const {
        auto load = [p](auto v) {
            std::memcpy(&v, p, sizeof v); // glTF is little endian, as the machines vkmorph runs on
            return v;
        };
        switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const double v = load(std::int8_t{});
            return normalized ? std::max(v / 127.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            const double v = load(std::uint8_t{});
            return normalized ? v / 255.0 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            const double v = load(std::int16_t{});
            return normalized ? std::max(v / 32767.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            const double v = load(std::uint16_t{});
            return normalized ? v / 65535.0 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return load(std::uint32_t{});
        case TINYGLTF_COMPONENT_TYPE_INT: return load(std::int32_t{});
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            const float v = load(float{});
            if (!std::isfinite(v)) throw error(name + ": a value that is not a finite number");
            return v;
        }
        default: throw error(name + ": unknown component type " + std::to_string(type));
        }
    }

    void applySparse(const tinygltf::Accessor& a, int n, int size, std::vector<double>& out, const std::string& name) const {
        const auto count = static_cast<std::size_t>(std::max(a.sparse.count, 0));
        if (a.sparse.count <= 0 || count > a.count) throw error(name + ": sparse count " + std::to_string(a.sparse.count) +
                                                                 " is not in 1.." + std::to_string(a.count));
        const int indexType = a.sparse.indices.componentType;
        const int indexSize = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(indexType));
        if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            throw error(name + ": sparse indices of component type " + std::to_string(indexType) + ", not an unsigned integer");
        const std::span<const unsigned char> indices = viewBytes(a.sparse.indices.bufferView, name + " sparse indices");
        const std::span<const unsigned char> values = viewBytes(a.sparse.values.bufferView, name + " sparse values");
        const auto indexOffset = static_cast<std::size_t>(std::max(a.sparse.indices.byteOffset, 0));
        const auto valueOffset = static_cast<std::size_t>(std::max(a.sparse.values.byteOffset, 0));
        if (a.sparse.indices.byteOffset < 0 || indexOffset > indices.size() ||
            count > (indices.size() - indexOffset) / std::size_t(indexSize))
            throw error(name + ": its sparse indices reach beyond their buffer view");
        if (a.sparse.values.byteOffset < 0 || valueOffset > values.size() ||
            count > (values.size() - valueOffset) / (std::size_t(n) * std::size_t(size)))
            throw error(name + ": its sparse values reach beyond their buffer view");
        for (std::size_t k = 0; k < count; ++k) {
            const auto target = static_cast<std::uint64_t>(
                component(indices.data() + indexOffset + k * std::size_t(indexSize), indexType, false, name));
            if (target >= a.count)
                throw error(name + ": sparse index " + std::to_string(target) + " is out of range (" +
                            std::to_string(a.count) + " elements)");
            for (int c = 0; c < n; ++c)
                out[target * std::size_t(n) + std::size_t(c)] =
                    component(values.data() + valueOffset + (k * std::size_t(n) + std::size_t(c)) * std::size_t(size),
                              a.componentType, a.normalized, name);
        }
    }

    std::size_t count(int index) const { return model.accessors[static_cast<std::size_t>(index)].count; }
};

glm::dmat4 localTransform(const tinygltf::Node& node, const Reader& r, std::size_t index) {
    const auto bad = [&](const char* what) {
        return r.error("node " + std::to_string(index) + ": " + what);
    };
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16) throw bad("its matrix does not have 16 numbers");
        glm::dmat4 m(1.0);
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 4; ++k) m[c][k] = node.matrix[std::size_t(4 * c + k)]; // column-major, as glTF
        return m;
    }
    glm::dmat4 t(1.0), rot(1.0), s(1.0);
    if (!node.translation.empty()) {
        if (node.translation.size() != 3) throw bad("its translation does not have 3 numbers");
        t[3] = glm::dvec4(node.translation[0], node.translation[1], node.translation[2], 1.0);
    }
    if (!node.rotation.empty()) {
        if (node.rotation.size() != 4) throw bad("its rotation does not have 4 numbers");
        glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]); // w, x, y, z
        const double len = glm::length(q);
        if (!(len > 0.0) || !std::isfinite(len)) throw bad("its rotation is not a unit quaternion");
        rot = glm::mat4_cast(q / len);
    }
    if (!node.scale.empty()) {
        if (node.scale.size() != 3) throw bad("its scale does not have 3 numbers");
        s[0][0] = node.scale[0];
        s[1][1] = node.scale[1];
        s[2][2] = node.scale[2];
    }
    return t * rot * s;
}

struct Instance {
    int mesh = -1;
    int node = -1;
    glm::dmat4 transform{1.0};
};

void collect(const Reader& r, int node, const glm::dmat4& parent, std::vector<bool>& seen, std::size_t depth,
             std::vector<Instance>& out) {
    const tinygltf::Model& m = r.model;
    if (node < 0 || static_cast<std::size_t>(node) >= m.nodes.size())
        throw r.error("node " + std::to_string(node) + " does not exist");
    const auto index = static_cast<std::size_t>(node);
    if (seen[index]) throw r.error("node " + std::to_string(node) + " appears twice in the scene's hierarchy");
    if (depth > kMaxNodeDepth) throw r.error("the node hierarchy is more than 1024 deep");
    seen[index] = true;
    const glm::dmat4 world = parent * localTransform(m.nodes[index], r, index);
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k)
            if (!std::isfinite(world[c][k])) throw r.error("node " + std::to_string(node) + ": its transform is not finite");
    if (m.nodes[index].mesh >= 0) {
        if (static_cast<std::size_t>(m.nodes[index].mesh) >= m.meshes.size())
            throw r.error("node " + std::to_string(node) + " names mesh " + std::to_string(m.nodes[index].mesh) +
                          ", which does not exist");
        out.push_back({m.nodes[index].mesh, node, world});
    }
    for (int child : m.nodes[index].children) collect(r, child, world, seen, depth + 1, out);
}

std::vector<std::string> targetNames(const tinygltf::Mesh& mesh, std::size_t count) {
    std::vector<std::string> names;
    if (mesh.extras.Has("targetNames") && mesh.extras.Get("targetNames").IsArray()) {
        const tinygltf::Value& list = mesh.extras.Get("targetNames");
        for (std::size_t k = 0; k < std::min(count, list.ArrayLen()); ++k)
            names.push_back(list.Get(int(k)).IsString() ? list.Get(int(k)).Get<std::string>() : std::string());
    }
    names.resize(count);
    for (std::size_t k = 0; k < count; ++k)
        if (names[k].empty()) names[k] = "target " + std::to_string(k);
    return names;
}

std::optional<int> attribute(const std::map<std::string, int>& attributes, const char* name) {
    const auto it = attributes.find(name);
    if (it == attributes.end()) return std::nullopt;
    return it->second;
}

struct Builder {
    const Reader& r;
    PolygonSoup soup;
    bool anyNormals = false, anyColors = false, anyTexcoords = false;
    std::vector<bool> hasNormal; // per vertex
    std::vector<MorphTarget> targets;
    int morphedNode = -1;

    void addPrimitive(const tinygltf::Primitive& p, std::size_t meshIndex, std::size_t primIndex, const Instance& inst,
                      bool morphed) {
        const std::string what = "mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(primIndex);
        const std::optional<int> position = attribute(p.attributes, "POSITION");
        if (!position) throw r.error(what + ": no POSITION attribute");
        const std::vector<double> pos = r.read(*position, (what + " POSITION").c_str(), {3});
        const std::size_t n = pos.size() / 3, base = soup.positions.size() / 3;
        if (base + n > kMaxSceneVertices)
            throw r.error("the scene places more than " + std::to_string(kMaxSceneVertices) + " vertices");
        const glm::dmat3 linear(inst.transform);
        const glm::dmat3 normalMatrix = glm::inverseTranspose(linear);
        for (std::size_t i = 0; i < n; ++i) {
            const glm::dvec4 v = inst.transform * glm::dvec4(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], 1.0);
            soup.positions.insert(soup.positions.end(), {v.x, v.y, v.z});
        }
        auto perVertex = [&](const char* name, std::initializer_list<int> components) -> std::vector<double> {
            const std::optional<int> a = attribute(p.attributes, name);
            if (!a) return {};
            std::vector<double> values = r.read(*a, (what + " " + name).c_str(), components);
            if (r.count(*a) != n)
                throw r.error(what + ": " + name + " has " + std::to_string(r.count(*a)) + " elements, POSITION " +
                              std::to_string(n));
            return values;
        };
        const std::vector<double> normals = perVertex("NORMAL", {3});
        const std::vector<double> colors = perVertex("COLOR_0", {3, 4});
        const std::vector<double> texcoords = perVertex("TEXCOORD_0", {2});
        soup.normals.resize(base + n, glm::vec3(0.0f));
        soup.colors.resize(base + n, glm::vec3(1.0f));
        soup.texcoords.resize(base + n, glm::vec2(0.0f));
        if (!normals.empty()) {
            anyNormals = true;
            for (std::size_t i = 0; i < n; ++i)
                soup.normals[base + i] = glm::vec3(normalMatrix * glm::dvec3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]));
        }
        if (!colors.empty()) {
            anyColors = true;
            const std::size_t k = colors.size() / n;
            for (std::size_t i = 0; i < n; ++i)
                soup.colors[base + i] = glm::vec3(colors[k * i], colors[k * i + 1], colors[k * i + 2]);
        }
        if (!texcoords.empty()) {
            anyTexcoords = true;
            for (std::size_t i = 0; i < n; ++i)
                soup.texcoords[base + i] = glm::vec2(texcoords[2 * i], 1.0 - texcoords[2 * i + 1]);
        }

        // Indices: of any unsigned type, or none (then every vertex in order).
        std::vector<std::uint32_t> indices;
        if (p.indices >= 0) {
            const std::vector<double> raw = r.read(p.indices, (what + " indices").c_str(), {1});
            const int type = r.model.accessors[static_cast<std::size_t>(p.indices)].componentType;
            if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
                throw r.error(what + ": indices of component type " + std::to_string(type) + ", not an unsigned integer");
            indices.reserve(raw.size());
            for (double d : raw) {
                if (d >= double(n))
                    throw r.error(what + ": index " + std::to_string(static_cast<std::uint64_t>(d)) + " is out of range (" +
                                  std::to_string(n) + " vertices)");
                indices.push_back(static_cast<std::uint32_t>(base + static_cast<std::size_t>(d)));
            }
        } else {
            indices.resize(n);
            for (std::size_t i = 0; i < n; ++i) indices[i] = static_cast<std::uint32_t>(base + i);
        }
        if (soup.corners.size() + 3 * indices.size() > kMaxSceneCorners)
            throw r.error("the scene has more than " + std::to_string(kMaxSceneCorners) + " triangle corners");
        const bool flip = glm::determinant(linear) < 0.0; // a mirroring transform turns the winding round
        auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
            if (flip) std::swap(b, c);
            soup.corners.insert(soup.corners.end(), {a, b, c});
            soup.faceSizes.push_back(3);
        };
        const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
        const std::size_t m = indices.size();
        switch (mode) {
        case TINYGLTF_MODE_TRIANGLES:
            if (m % 3 != 0) throw r.error(what + ": " + std::to_string(m) + " indices, not a multiple of 3");
            for (std::size_t i = 0; i + 2 < m; i += 3) triangle(indices[i], indices[i + 1], indices[i + 2]);
            break;
        case TINYGLTF_MODE_TRIANGLE_STRIP:
            for (std::size_t i = 0; i + 2 < m; ++i) {
                if (i % 2 == 0) triangle(indices[i], indices[i + 1], indices[i + 2]);
                else triangle(indices[i + 1], indices[i], indices[i + 2]);
            }
            break;
        case TINYGLTF_MODE_TRIANGLE_FAN:
            for (std::size_t i = 1; i + 1 < m; ++i) triangle(indices[0], indices[i], indices[i + 1]);
            break;
        case TINYGLTF_MODE_POINTS: soup.pointVertices.insert(soup.pointVertices.end(), indices.begin(), indices.end()); break;
        case TINYGLTF_MODE_LINE:
            for (std::size_t i = 0; i + 1 < m; i += 2) {
                soup.lineSizes.push_back(2);
                soup.lineVertices.insert(soup.lineVertices.end(), {indices[i], indices[i + 1]});
            }
            break;
        case TINYGLTF_MODE_LINE_STRIP:
        case TINYGLTF_MODE_LINE_LOOP:
            soup.lineSizes.push_back(static_cast<std::uint32_t>(m + (mode == TINYGLTF_MODE_LINE_LOOP && m > 0 ? 1 : 0)));
            soup.lineVertices.insert(soup.lineVertices.end(), indices.begin(), indices.end());
            if (mode == TINYGLTF_MODE_LINE_LOOP && m > 0) soup.lineVertices.push_back(indices[0]);
            break;
        default: throw r.error(what + ": unknown mode " + std::to_string(mode));
        }

        // Morph targets: deltas in the node's space, zero for vertices of meshes that are not the morphed one.
        for (MorphTarget& t : targets) {
            t.positions.resize(base + n, glm::vec3(0.0f));
            if (!t.normals.empty()) t.normals.resize(base + n, glm::vec3(0.0f));
        }
        if (!morphed) return;
        for (std::size_t k = 0; k < p.targets.size(); ++k) {
            const std::string targetWhat = what + " target " + std::to_string(k);
            for (const auto& [name, accessor] : p.targets[k]) {
                if (name != "POSITION" && name != "NORMAL") continue; // TANGENT and others are not used
                const std::vector<double> delta = r.read(accessor, (targetWhat + " " + name).c_str(), {3});
                if (delta.size() / 3 != n)
                    throw r.error(targetWhat + ": " + name + " has " + std::to_string(delta.size() / 3) +
                                  " elements, its primitive's POSITION " + std::to_string(n));
                MorphTarget& t = targets[k];
                std::vector<glm::vec3>& into = name == "POSITION" ? t.positions : t.normals;
                into.resize(base + n, glm::vec3(0.0f));
                const glm::dmat3& m3 = name == "POSITION" ? linear : normalMatrix;
                for (std::size_t i = 0; i < n; ++i)
                    into[base + i] = glm::vec3(m3 * glm::dvec3(delta[3 * i], delta[3 * i + 1], delta[3 * i + 2]));
            }
        }
    }
};

std::optional<Interpolation> interpolationOf(const std::string& s) {
    if (s.empty() || s == "LINEAR") return Interpolation::Linear;
    if (s == "STEP") return Interpolation::Step;
    if (s == "CUBICSPLINE") return Interpolation::CubicSpline;
    return std::nullopt;
}

std::vector<WeightsAnimation> readAnimations(const Reader& r, int morphedNode, std::size_t targetCount) {
    std::vector<WeightsAnimation> out;
    for (std::size_t a = 0; a < r.model.animations.size(); ++a) {
        const tinygltf::Animation& anim = r.model.animations[a];
        WeightsAnimation w;
        w.name = anim.name.empty() ? "animation " + std::to_string(a) : anim.name;
        w.channels = anim.channels.size();
        const std::string what = "animation " + std::to_string(a);
        for (const tinygltf::AnimationChannel& c : anim.channels) {
            if (c.sampler < 0 || static_cast<std::size_t>(c.sampler) >= anim.samplers.size())
                throw r.error(what + ": a channel names sampler " + std::to_string(c.sampler) + ", which does not exist");
            if (c.target_path != "weights" || c.target_node != morphedNode || morphedNode < 0 || !w.times.empty()) continue;
            const tinygltf::AnimationSampler& s = anim.samplers[static_cast<std::size_t>(c.sampler)];
            const std::optional<Interpolation> kind = interpolationOf(s.interpolation);
            if (!kind) throw r.error(what + ": unknown interpolation '" + s.interpolation + "'");
            w.interpolation = *kind;
            const std::vector<double> times = r.read(s.input, (what + " input").c_str(), {1});
            const std::vector<double> values = r.read(s.output, (what + " output").c_str(), {1});
            for (std::size_t i = 0; i < times.size(); ++i)
                if (!std::isfinite(times[i]) || times[i] < 0.0 || (i > 0 && times[i] < times[i - 1]))
                    throw r.error(what + ": its keyframe times are not non-negative and increasing");
            const std::size_t per = targetCount * (*kind == Interpolation::CubicSpline ? 3 : 1);
            if (values.size() != times.size() * per)
                throw r.error(what + ": " + std::to_string(values.size()) + " weights for " + std::to_string(times.size()) +
                              " keyframes of " + std::to_string(targetCount) + " targets (" +
                              std::to_string(times.size() * per) + " expected)");
            w.times.assign(times.begin(), times.end());
            w.values.assign(values.begin(), values.end());
        }
        out.push_back(std::move(w));
    }
    return out;
}

// Files the glTF names, read with the bounds of mesh files: regular files only (not devices), at most 1 GiB.
bool readBounded(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        if (err) *err = "not a regular file";
        return false;
    }
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec || size > kMaxObjFileBytes) {
        if (err) *err = ec ? ec.message() : "larger than 1 GiB";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    out->resize(static_cast<std::size_t>(size));
    if (!in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size))) {
        if (err) *err = "cannot be read";
        return false;
    }
    return true;
}
bool fileExists(const std::string& path, void*) {
    std::error_code ec;
    return fs::exists(path, ec);
}
std::string expandNothing(const std::string& path, void*) { return path; }
bool writeNothing(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err = "vkmorph writes no files while loading";
    return false;
}
// Images are not used: nothing is decoded.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
    return true;
}

// tinygltf's error text, first line, without its trailing newline, and cut short (it may quote a whole data: URI).
std::string firstLine(const std::string& text) {
    std::string line = text.substr(0, text.find('\n'));
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.size() > 160) line = line.substr(0, 150) + "...";
    return line;
}

// nlohmann-json's "[json.exception.parse_error.101] parse error at line L, column C: what" as "source:L: what".
Error loadError(const std::string& source, const std::string& message) {
    std::string text = message;
    if (text.starts_with("[json.exception.")) text = text.substr(std::min(text.size(), text.find("] ") + 2));
    unsigned line = 0, column = 0;
    int used = 0;
    if (std::sscanf(text.c_str(), "parse error at line %u, column %u: %n", &line, &column, &used) == 2 && used > 0)
        return inputError(source, line, "not valid JSON at column " + std::to_string(column) + ": " + text.substr(std::size_t(used)));
    return inputError(source, 0, "not a valid glTF file: " + text);
}

tinygltf::Model parseModel(std::string_view bytes, const std::string& source, const fs::path* file,
                           std::vector<std::string>& warnings) {
    if (bytes.size() > std::numeric_limits<unsigned int>::max()) throw inputError(source, 0, kObjFileTooLarge);
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(skipImage, nullptr);
    // Without a file there is no directory: an external buffer is then "not found".
    loader.SetFsCallbacks({fileExists, expandNothing, readBounded, writeNothing, nullptr});
    const std::string baseDir = file ? (file->parent_path().empty() ? "." : file->parent_path().string())
                                     : std::string("/nonexistent-directory-for-memory-input");
    tinygltf::Model model;
    std::string err, warn;
    bool ok = false;
    try {
        if (bytes.starts_with("glTF"))
            ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                             static_cast<unsigned int>(bytes.size()), baseDir);
        else
            ok = loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()),
                                            baseDir);
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const std::exception& e) {
        throw inputError(source, 0, std::string("not a valid glTF file (") + e.what() + ")");
    }
    if (!ok || !err.empty()) throw loadError(source, firstLine(err.empty() ? warn : err));
    if (!model.asset.version.starts_with("2."))
        throw inputError(source, 0, "glTF " + (model.asset.version.empty() ? std::string("without a version") : model.asset.version) +
                                        ": vkmorph reads glTF 2.0");
    if (!warn.empty()) warnings.push_back(source + ": " + firstLine(warn));
    return model;
}

} // namespace

MeshData loadGltf(std::string_view bytes, const std::string& source, const fs::path* file,
                  std::vector<std::string>* warningsOut) {
    std::vector<std::string> warnings;
    const tinygltf::Model model = parseModel(bytes, source, file, warnings);
    const Reader r{model, source};

    // The default scene, else the first; a file with no scenes shows every root node.
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        const int s = model.defaultScene >= 0 ? model.defaultScene : 0;
        if (static_cast<std::size_t>(s) >= model.scenes.size())
            throw r.error("the default scene " + std::to_string(s) + " does not exist");
        roots = model.scenes[static_cast<std::size_t>(s)].nodes;
    } else {
        std::vector<bool> child(model.nodes.size(), false);
        for (const tinygltf::Node& n : model.nodes)
            for (int c : n.children)
                if (c >= 0 && static_cast<std::size_t>(c) < child.size()) child[static_cast<std::size_t>(c)] = true;
        for (std::size_t i = 0; i < model.nodes.size(); ++i)
            if (!child[i]) roots.push_back(static_cast<int>(i));
    }
    std::vector<Instance> instances;
    std::vector<bool> seen(model.nodes.size(), false);
    for (int root : roots) collect(r, root, glm::dmat4(1.0), seen, 0, instances);
    if (instances.empty()) throw r.error("no vertices: the scene has no meshes");

    auto scene = std::make_shared<SceneContents>();
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        const tinygltf::Mesh& mesh = model.meshes[m];
        SceneMeshSummary summary;
        summary.name = mesh.name.empty() ? "mesh " + std::to_string(m) : mesh.name;
        summary.primitives = mesh.primitives.size();
        summary.targets = mesh.primitives.empty() ? 0 : mesh.primitives[0].targets.size();
        summary.targetNames = targetNames(mesh, summary.targets);
        for (const Instance& inst : instances) summary.instances += static_cast<std::size_t>(inst.mesh) == m;
        scene->meshes.push_back(std::move(summary));
    }

    Builder builder{r, {}, false, false, false, {}, {}, -1};
    const Instance* morphed = nullptr;
    for (const Instance& inst : instances) {
        const tinygltf::Mesh& mesh = model.meshes[static_cast<std::size_t>(inst.mesh)];
        const std::size_t targetCount = mesh.primitives.empty() ? 0 : mesh.primitives[0].targets.size();
        for (const tinygltf::Primitive& p : mesh.primitives)
            if (p.targets.size() != targetCount)
                throw r.error("mesh " + std::to_string(inst.mesh) + ": its primitives have different numbers of targets");
        if (!morphed && targetCount > 0) {
            morphed = &inst;
            builder.morphedNode = inst.node;
            const std::vector<std::string> names = targetNames(mesh, targetCount);
            const std::size_t before = builder.soup.positions.size() / 3;
            for (std::size_t k = 0; k < targetCount; ++k)
                builder.targets.push_back({names[k], std::vector<glm::vec3>(before, glm::vec3(0.0f)), {}});
            const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(inst.node)];
            const std::vector<double>& w = !node.weights.empty() ? node.weights : mesh.weights;
            if (!w.empty() && w.size() != targetCount)
                throw r.error("mesh " + std::to_string(inst.mesh) + ": " + std::to_string(w.size()) + " weights for " +
                              std::to_string(targetCount) + " targets");
            scene->weights.assign(targetCount, 0.0f);
            for (std::size_t k = 0; k < w.size(); ++k) scene->weights[k] = static_cast<float>(w[k]);
        } else if (targetCount > 0) {
            warnings.push_back(source + ": the morph targets of node " + std::to_string(inst.node) +
                               " are not used (only the first morphed mesh's are)");
        }
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p)
            builder.addPrimitive(mesh.primitives[p], static_cast<std::size_t>(inst.mesh), p, inst, &inst == morphed);
    }
    // A target with normals keeps them for every vertex; one whose primitives had none gets zeros.
    const std::size_t n = builder.soup.positions.size() / 3;
    for (MorphTarget& t : builder.targets) {
        t.positions.resize(n, glm::vec3(0.0f));
        if (!t.normals.empty()) t.normals.resize(n, glm::vec3(0.0f));
    }
    if (!builder.anyNormals) builder.soup.normals.clear();
    if (!builder.anyColors) builder.soup.colors.clear();
    if (!builder.anyTexcoords) builder.soup.texcoords.clear();
    if (n == 0) throw r.error("no vertices: the scene's meshes have none");

    MeshData mesh = buildPolygonMesh(std::move(builder.soup), source);
    mesh.format = bytes.starts_with("glTF") ? "glTF binary (GLB)" : "glTF";
    scene->targets = std::move(builder.targets);
    scene->animations = readAnimations(r, builder.morphedNode, scene->targets.size());
    mesh.scene = std::move(scene);
    mesh.warnings = warnings;
    if (warningsOut) warningsOut->insert(warningsOut->end(), warnings.begin(), warnings.end());
    return mesh;
}

} // namespace vkmorph

namespace vkmorph {
namespace {

// Appends `values` to the buffer as a view and an accessor of `type` (float components, or unsigned ints for
// indices); min and max where glTF wants them (positions, animation times).
struct GltfOut {
    tinygltf::Model model;

    int add(const void* data, std::size_t bytes, int componentType, int type, std::size_t count, int target,
            bool bounds, std::size_t components) {
        std::vector<unsigned char>& buffer = model.buffers[0].data;
        while (buffer.size() % 4 != 0) buffer.push_back(0);
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = buffer.size();
        view.byteLength = bytes;
        view.target = target;
        const auto* p = static_cast<const unsigned char*>(data);
        buffer.insert(buffer.end(), p, p + bytes);
        model.bufferViews.push_back(view);
        tinygltf::Accessor a;
        a.bufferView = int(model.bufferViews.size()) - 1;
        a.componentType = componentType;
        a.type = type;
        a.count = count;
        if (bounds && componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
            const float* f = static_cast<const float*>(data);
            a.minValues.assign(components, INFINITY);
            a.maxValues.assign(components, -INFINITY);
            for (std::size_t i = 0; i < count; ++i)
                for (std::size_t c = 0; c < components; ++c) {
                    a.minValues[c] = std::min(a.minValues[c], double(f[i * components + c]));
                    a.maxValues[c] = std::max(a.maxValues[c], double(f[i * components + c]));
                }
        }
        model.accessors.push_back(a);
        return int(model.accessors.size()) - 1;
    }
    int vec3(const std::vector<glm::vec3>& v, bool bounds) {
        return add(v.data(), v.size() * sizeof(glm::vec3), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, v.size(),
                   TINYGLTF_TARGET_ARRAY_BUFFER, bounds, 3);
    }
};

} // namespace

std::vector<std::uint8_t> encodeGltf(const GltfMorphOut& m, bool binary) {
    GltfOut out;
    tinygltf::Model& model = out.model;
    model.asset.version = "2.0";
    model.asset.generator = "vkmorph";
    model.buffers.emplace_back();
    const std::size_t n = m.positions.size();

    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.attributes["POSITION"] = out.vec3(m.positions, true);
    prim.attributes["NORMAL"] = out.vec3(m.normals, false);
    if (m.colors.size() == n && n > 0) prim.attributes["COLOR_0"] = out.vec3(m.colors, false);
    if (m.texcoords.size() == n && n > 0) {
        std::vector<glm::vec2> uv(m.texcoords);
        for (glm::vec2& t : uv) t.y = 1.0f - t.y; // glTF's V runs down
        prim.attributes["TEXCOORD_0"] = out.add(uv.data(), uv.size() * sizeof(glm::vec2), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                                TINYGLTF_TYPE_VEC2, n, TINYGLTF_TARGET_ARRAY_BUFFER, false, 2);
    }
    prim.indices = out.add(m.triangles.data(), m.triangles.size() * 4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                           TINYGLTF_TYPE_SCALAR, m.triangles.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, false, 1);
    tinygltf::Mesh mesh;
    mesh.name = "morph";
    std::vector<tinygltf::Value> names;
    for (std::size_t k = 0; k < m.targetPositions.size(); ++k) {
        std::vector<glm::vec3> dp(n), dn(n);
        for (std::size_t i = 0; i < n; ++i) {
            dp[i] = m.targetPositions[k][i] - m.positions[i];
            dn[i] = m.targetNormals[k][i] - m.normals[i];
        }
        prim.targets.push_back({{"POSITION", out.vec3(dp, true)}, {"NORMAL", out.vec3(dn, false)}});
        names.emplace_back(k < m.targetNames.size() ? m.targetNames[k] : "target " + std::to_string(k));
        mesh.weights.push_back(0.0);
    }
    mesh.primitives.push_back(prim);
    if (!names.empty()) mesh.extras = tinygltf::Value(tinygltf::Value::Object{{"targetNames", tinygltf::Value(names)}});
    model.meshes.push_back(mesh);
    tinygltf::Node node;
    node.mesh = 0;
    node.name = "morph";
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes = {0};
    model.scenes.push_back(scene);
    model.defaultScene = 0;

    if (!m.times.empty() && !m.targetPositions.empty()) {
        tinygltf::AnimationSampler sampler;
        sampler.input = out.add(m.times.data(), m.times.size() * 4, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR,
                                m.times.size(), 0, true, 1);
        sampler.output = out.add(m.weights.data(), m.weights.size() * 4, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                 TINYGLTF_TYPE_SCALAR, m.weights.size(), 0, false, 1);
        sampler.interpolation = "LINEAR";
        // Animation data is not a vertex or index buffer: its views name no target.
        model.bufferViews[std::size_t(model.accessors[std::size_t(sampler.input)].bufferView)].target = 0;
        model.bufferViews[std::size_t(model.accessors[std::size_t(sampler.output)].bufferView)].target = 0;
        tinygltf::AnimationChannel channel;
        channel.sampler = 0;
        channel.target_node = 0;
        channel.target_path = "weights";
        tinygltf::Animation animation;
        animation.name = "morph";
        animation.samplers.push_back(sampler);
        animation.channels.push_back(channel);
        model.animations.push_back(animation);
    }

    std::ostringstream stream;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, stream, /*prettyPrint=*/!binary, binary))
        throw Error(ErrorKind::Runtime, "tinygltf could not write the glTF");
    const std::string bytes = stream.str();
    return {bytes.begin(), bytes.end()};
}

} // namespace vkmorph
