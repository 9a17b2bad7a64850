// Meshes, geometry, the engine, morphs, renderers and writers of <vkmorph/vkmorph.hpp> as Python objects. Arrays
// in are checked here for shape and type (the library checks the values); frames out are numpy arrays that own the
// library's image buffer. The GIL is released wherever the library works (loading, building a morph, the device,
// encoding).
#include <algorithm>
#include <climits>
#include <cstring>
#include <deque>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "python/bindings.h"

namespace vkmorph::python {

namespace {

std::string shapeOf(const py::array& a) {
    std::string out = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) out += (i ? ", " : "") + std::to_string(a.shape(i));
    return out + (a.ndim() == 1 ? ",)" : ")");
}

std::string dtypeOf(const py::array& a) { return py::str(a.dtype()); }

// `given` as an array of `columns` columns; a sequence that is not an ndarray goes through numpy.asarray.
py::array asRows(const py::handle& given, const char* argument, std::size_t columns, const char* what) {
    py::array a;
    if (py::isinstance<py::array>(given)) {
        a = py::reinterpret_borrow<py::array>(given);
    } else {
        try {
            a = py::module_::import("numpy").attr("asarray")(given);
        } catch (py::error_already_set& e) {
            argumentError(argument, "is not an array of " + std::string(what) + " (" + e.what() + ")");
        }
    }
    if (a.ndim() == 1 && a.size() == 0) a = py::array(a.attr("reshape")(0, columns));
    if (a.ndim() != 2 || a.shape(1) != py::ssize_t(columns))
        argumentError(argument, "needs an N x " + std::to_string(columns) + " array, not one of shape " + shapeOf(a));
    return a;
}

// N x columns floats, as a C-ordered float32 array (the given one where it is that already).
py::array_t<float, py::array::c_style> floatRows(const py::handle& given, const char* argument, std::size_t columns) {
    const bool fromArray = py::isinstance<py::array>(given);
    py::array a = asRows(given, argument, columns, "numbers");
    const char kind = a.dtype().kind();
    // An ndarray says what it holds: float32 or float64. A list of numbers is taken as numbers.
    if (!(kind == 'f' && (a.itemsize() == 4 || a.itemsize() == 8)) && !(!fromArray && (kind == 'i' || kind == 'u')))
        argumentError(argument, "has dtype " + dtypeOf(a) + ", not float32 or float64");
    return py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(a);
}

// M x columns vertex indices (any integer dtype), as 32-bit indices.
std::vector<std::uint32_t> indexRows(const py::handle& given, const char* argument, std::size_t columns) {
    py::array a = asRows(given, argument, columns, "integers");
    const char kind = a.dtype().kind();
    if (kind != 'i' && kind != 'u') argumentError(argument, "has dtype " + dtypeOf(a) + ", not an integer type");
    std::vector<std::uint32_t> out;
    if (a.size() == 0) return out;
    if (kind == 'i') {
        long long least = a.attr("min")().cast<long long>();
        if (least < 0) argumentError(argument, "holds the negative index " + std::to_string(least));
    }
    unsigned long long most = a.attr("max")().cast<unsigned long long>();
    if (most > UINT32_MAX) argumentError(argument, "holds the index " + std::to_string(most) + ", beyond 32 bits");
    auto indices = py::array_t<std::uint32_t, py::array::c_style | py::array::forcecast>::ensure(a);
    out.assign(indices.data(), indices.data() + indices.size());
    return out;
}

std::vector<float> floatVector(const py::handle& given, const char* argument, std::size_t columns) {
    if (given.is_none()) return {};
    auto a = floatRows(given, argument, columns);
    return {a.data(), a.data() + a.size()};
}

std::vector<std::uint32_t> indexVector(const py::handle& given, const char* argument, std::size_t columns) {
    if (given.is_none()) return {};
    return indexRows(given, argument, columns);
}

Mesh meshFromNumpy(const py::handle& positions, const py::handle& triangles, const py::handle& normals,
                   const std::string& name) {
    auto p = floatRows(positions, "positions", 3);
    std::vector<std::uint32_t> t = indexRows(triangles, "triangles", 3);
    std::optional<py::array_t<float, py::array::c_style>> n;
    if (!normals.is_none()) n = floatRows(normals, "normals", 3);
    std::span<const float> ps(p.data(), std::size_t(p.size()));
    std::span<const float> ns = n ? std::span<const float>(n->data(), std::size_t(n->size())) : std::span<const float>();
    py::gil_scoped_release release;
    return Mesh::fromArrays(ps, t, ns, name);
}

py::dict infoDict(const MeshInfo& info) {
    auto vec = [](const Vec3& v) { return py::make_tuple(v.x, v.y, v.z); };
    py::dict d;
    d["source"] = info.source;
    d["vertices"] = info.vertices;
    d["triangles"] = info.triangles;
    d["edges"] = info.edges;
    d["points"] = info.points;
    d["normalsFromFile"] = info.normalsFromFile;
    d["texcoords"] = info.texcoords;
    d["colors"] = info.colors;
    d["bounds"] = py::dict(py::arg("min") = vec(info.bounds.min), py::arg("max") = vec(info.bounds.max));
    d["diagonal"] = info.diagonal;
    d["components"] = info.components;
    d["boundaryEdges"] = info.boundaryEdges;
    d["nonManifoldEdges"] = info.nonManifoldEdges;
    d["nonManifoldVertices"] = info.nonManifoldVertices;
    d["degenerateFaces"] = info.degenerateFaces;
    d["looseVertices"] = info.looseVertices;
    d["eulerCharacteristic"] = info.eulerCharacteristic;
    d["genus"] = info.genus;
    d["warnings"] = info.warnings;
    d["format"] = info.format;
    py::list meshes, targets, animations;
    for (const SceneMeshInfo& s : info.sceneMeshes)
        meshes.append(py::dict(py::arg("name") = s.name, py::arg("instances") = s.instances,
                               py::arg("primitives") = s.primitives, py::arg("targets") = s.targets));
    for (const MorphTargetInfo& t : info.targets)
        targets.append(py::dict(py::arg("name") = t.name, py::arg("defaultWeight") = t.defaultWeight));
    for (const AnimationInfo& a : info.animations)
        animations.append(py::dict(py::arg("name") = a.name, py::arg("channels") = a.channels,
                                   py::arg("movesWeights") = a.movesWeights, py::arg("interpolation") = a.interpolation,
                                   py::arg("duration") = a.duration, py::arg("keyframes") = a.keyframes));
    d["sceneMeshes"] = meshes;
    d["targets"] = targets;
    d["animations"] = animations;
    return d;
}

// A Renderer and the engine it draws with. Every use of the device holds the engine's lock (taken with the GIL
// released: see EngineHandle).
struct RendererHandle {
    RendererHandle(std::shared_ptr<EngineHandle> e, const Morph& morph, const RenderSettings& settings)
        : engine(std::move(e)), renderer(std::in_place, engine->engine, morph, settings) {}
    ~RendererHandle() {
        auto destroy = [this] {
            std::lock_guard lock(engine->device);
            renderer.reset();
        };
        if (PyGILState_Check()) {
            py::gil_scoped_release release;
            destroy();
        } else {
            destroy();
        }
    }
    RendererHandle(const RendererHandle&) = delete;
    RendererHandle& operator=(const RendererHandle&) = delete;

    std::shared_ptr<EngineHandle> engine;
    std::optional<Renderer> renderer;
};

// Runs `work` on the engine's device: the GIL released first, then the engine's lock taken (see EngineHandle).
template <class Work> auto onDevice(EngineHandle& engine, Work&& work) {
    py::gil_scoped_release release;
    std::lock_guard lock(engine.device);
    return work();
}

// Frames at the given times, drawn through the library's pipeline a few at a time.
struct FrameIterator {
    static constexpr std::size_t kBatch = 8; // frames in flight at once, and kept until taken

    py::object owner; // the Python Renderer, kept alive
    RendererHandle* handle = nullptr;
    std::vector<double> times;
    std::size_t next = 0;
    std::deque<RgbaImage> ready;
    bool busy = false; // drawing, with the GIL released: a second thread must not come in

    py::array take() {
        if (busy) throw py::value_error("FrameIterator: already drawing in another thread");
        if (ready.empty()) {
            if (next >= times.size()) throw py::stop_iteration();
            std::size_t count = std::min(kBatch, times.size() - next);
            busy = true;
            try {
                onDevice(*handle->engine, [&] {
                    handle->renderer->renderFrames(std::span(times).subspan(next, count),
                                                   [this](std::size_t, const RgbaImage& f) { ready.push_back(f); });
                });
            } catch (...) {
                busy = false;
                ready.clear();
                next = times.size(); // a failed iterator is finished
                throw;
            }
            busy = false;
            next += count;
        }
        RgbaImage frame = std::move(ready.front());
        ready.pop_front();
        return frameArray(std::move(frame));
    }
};

Geometry geometryFromNumpy(const py::object& positions, const py::object& triangles, const py::object& normals,
                           const py::object& colors, const py::object& texcoords, const py::object& edges) {
    return Geometry{.positions = floatVector(positions, "positions", 3),
                    .normals = floatVector(normals, "normals", 3),
                    .colors = floatVector(colors, "colors", 3),
                    .texcoords = floatVector(texcoords, "texcoords", 2),
                    .triangles = indexVector(triangles, "triangles", 3),
                    .edges = indexVector(edges, "edges", 2)};
}

// A read-only rows x columns view of one of an object's arrays, given by a getter (a Mesh's, a span) or a member
// (a Geometry's, a vector): the view keeps the Python object, and so the array, alive.
template <class T, class Element>
auto arrayView(std::span<const Element> (T::*getter)() const, std::size_t columns) {
    return [getter, columns](const py::object& self) {
        std::span<const Element> v = (self.cast<const T&>().*getter)();
        return viewOf(v.data(), v.size() / columns, columns, self);
    };
}
template <class T, class Element> auto arrayView(std::vector<Element> T::*member, std::size_t columns) {
    return [member, columns](const py::object& self) {
        const std::vector<Element>& v = self.cast<const T&>().*member;
        return viewOf(v.data(), v.size() / columns, columns, self);
    };
}

void bindMesh(py::module_& m) {
    py::class_<Mesh>(m, "Mesh",
                     "A triangle mesh: vertices (positions, unit normals, optional colours and texture coordinates) "
                     "and triangles, plus the edges and points to draw. Immutable and cheap to copy (copies share "
                     "the data); its arrays are read-only views of it.")
        .def(py::init<>(), "An empty mesh.")
        .def_static("load", &Mesh::load, py::arg("path"), py::call_guard<py::gil_scoped_release>(),
                    "A mesh file (OBJ, PLY, STL, OFF, glTF 2.0 .gltf/.glb), validated (errors name the file and "
                    "line); the format comes from the content where it says, else from the extension.")
        .def_static(
            "parse",
            [](const py::bytes& data, const std::string& name) {
                std::string bytes = data;
                py::gil_scoped_release release;
                return Mesh::parse(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), name);
            },
            py::arg("data"), py::arg("name"),
            "The same from bytes in memory; `name` (its extension too) is what detection and messages use. A glTF "
            "must hold its buffers (a .glb, or data: URIs).")
        .def_static("fromArrays", &meshFromNumpy, py::arg("positions"), py::arg("triangles"),
                    py::arg("normals") = py::none(), py::arg("name") = "mesh from memory",
                    "From arrays: positions N x 3 (float32 or float64), triangles M x 3 vertex indices (any "
                    "integer type; counter-clockwise seen from outside), normals N x 3 or None (then computed, "
                    "area-weighted). An Input Error for shapes or types that do not fit, indices out of range or "
                    "coordinates that are not finite.")
        .def_static("demoSphere", &Mesh::demoSphere, "The built-in demo sphere.")
        .def_static("demoCube", &Mesh::demoCube, "The built-in demo rounded cube.")
        .def_static("generatedPair", &Mesh::generatedPair, py::arg("vertices"), py::arg("withEdges") = true,
                    py::call_guard<py::gil_scoped_release>(),
                    "The benchmark's sphere and rounded cube of about `vertices` vertices each, corresponding "
                    "vertex by vertex (the cube carries positions and normals only: a blend-shape target).")
        .def("source", &Mesh::source, "Where it came from: the file, or the name it was given.")
        .def("vertexCount", &Mesh::vertexCount)
        .def("triangleCount", &Mesh::triangleCount)
        .def("edgeCount", &Mesh::edgeCount, "Drawn in the wire modes.")
        .def("positions", arrayView(&Mesh::positions, 3), "N x 3 float32, read-only.")
        .def("normals", arrayView(&Mesh::normals, 3), "N x 3 float32 unit normals, read-only.")
        .def("triangles", arrayView(&Mesh::triangles, 3), "M x 3 uint32, read-only.")
        .def("targetCount", &Mesh::targetCount, "glTF morph targets (0 for other formats).")
        .def("target", &Mesh::target, py::arg("k"), "The mesh with glTF morph target k's deltas added in full.")
        .def("defaultWeights", &Mesh::defaultWeights, "The glTF node's weights, else its mesh's, else 0s.")
        .def("animationWeights", &Mesh::animationWeights, py::arg("animation"), py::arg("seconds"),
             "The weights of glTF animation `animation` (index) at `seconds` as its sampler interpolates them "
             "(clamped to its keyframes).")
        .def(
            "info",
            [](const Mesh& mesh) {
                MeshInfo info;
                {
                    py::gil_scoped_release release;
                    info = mesh.info();
                }
                return infoDict(info);
            },
            "Counts, bounds, components, boundaries and genus as a dict (the fields of the C++ MeshInfo; genus -1: "
            "not a closed, consistently wound manifold).")
        .def("__repr__", [](const Mesh& mesh) {
            return "<vkmorph.Mesh '" + mesh.source() + "': " + std::to_string(mesh.vertexCount()) + " vertices, " +
                   std::to_string(mesh.triangleCount()) + " triangles>";
        });

    m.def("loadMesh", &loadMesh, py::arg("path"), py::call_guard<py::gil_scoped_release>(), "Mesh.load.");
    m.def("meshFromArrays", &meshFromNumpy, py::arg("positions"), py::arg("triangles"),
          py::arg("normals") = py::none(), py::arg("name") = "mesh from memory", "Mesh.fromArrays.");

    py::class_<Geometry>(m, "Geometry",
                         "Geometry as arrays: the morph at some t, or one end of a correspondence. Immutable; its "
                         "arrays are read-only views of it.")
        .def(py::init(&geometryFromNumpy), py::arg("positions"), py::arg("triangles"),
             py::arg("normals") = py::none(), py::arg("colors") = py::none(), py::arg("texcoords") = py::none(),
             py::arg("edges") = py::none(),
             "From arrays (copied), for saveObj: positions N x 3, triangles M x 3, normals and colors N x 3, "
             "texcoords N x 2, edges E x 2 (None: none).")
        .def_property_readonly("positions", arrayView(&Geometry::positions, 3), "N x 3 float32.")
        .def_property_readonly("normals", arrayView(&Geometry::normals, 3), "N x 3 float32, unit length.")
        .def_property_readonly("colors", arrayView(&Geometry::colors, 3), "N x 3 float32, or 0 x 3.")
        .def_property_readonly("texcoords", arrayView(&Geometry::texcoords, 2), "N x 2 float32, or 0 x 2.")
        .def_property_readonly("triangles", arrayView(&Geometry::triangles, 3), "M x 3 uint32.")
        .def_property_readonly("edges", arrayView(&Geometry::edges, 2), "E x 2 uint32.")
        .def("__repr__", [](const Geometry& g) {
            return "<vkmorph.Geometry: " + std::to_string(g.positions.size() / 3) + " vertices, " +
                   std::to_string(g.triangles.size() / 3) + " triangles>";
        });

    m.def("saveGltf", py::overload_cast<const std::filesystem::path&, const Geometry&>(&saveGltf), py::arg("path"),
          py::arg("geometry"), py::call_guard<py::gil_scoped_release>(),
          "Writes geometry as a glTF 2.0 file, atomically: binary (GLB) when the name ends in .glb, else JSON with "
          "the buffer inside (a data: URI).");
    m.def(
        "saveGltf",
        [](const std::filesystem::path& path, const Morph& morph, const std::vector<double>& times, double fps) {
            return saveGltf(path, morph, times, fps);
        },
        py::arg("path"), py::arg("morph"), py::arg("times") = std::vector<double>{}, py::arg("fps") = 30.0,
        py::call_guard<py::gil_scoped_release>(),
        "Writes the morph as one glTF 2.0 mesh with morph targets, atomically: the base is the first keyframe's "
        "shape, target k reaches keyframe k + 1; `times` (e.g. sequenceTimes(morph, 30)) played at `fps` become a "
        "LINEAR weights animation. Keyframes of other topologies are carried onto the first segment's mesh; the "
        "GltfMorphReport says how faithful each carried target is.");
    m.def("saveObj", &saveObj, py::arg("path"), py::arg("geometry"), py::call_guard<py::gil_scoped_release>(),
          "Writes geometry as a Wavefront OBJ file, atomically.");
    m.def(
        "saveFile",
        [](const std::filesystem::path& path, const py::bytes& data) {
            std::string bytes = data;
            py::gil_scoped_release release;
            saveFile(path, std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
        },
        py::arg("path"), py::arg("data"),
        "Bytes as a file, atomically (a temporary name beside it, then a rename): it is whole or not there.");
    m.def(
        "savePng",
        [](const std::filesystem::path& path, const py::handle& frame) {
            RgbaImage image = imageFromArray(frame, "image");
            py::gil_scoped_release release;
            savePng(path, image);
        },
        py::arg("path"), py::arg("image"), "A frame (H x W x 4 uint8) as a PNG file, atomically.");
    m.def(
        "encodePng",
        [](const py::handle& frame) {
            RgbaImage image = imageFromArray(frame, "image");
            std::vector<std::uint8_t> png;
            {
                py::gil_scoped_release release;
                png = encodePng(image);
            }
            return py::bytes(reinterpret_cast<const char*>(png.data()), png.size());
        },
        py::arg("image"), "A frame (H x W x 4 uint8) as PNG bytes.");
}

void bindDevice(py::module_& m) {
    m.def("listDevices", &listDevices, py::call_guard<py::gil_scoped_release>(),
          "The Vulkan devices of this machine, usable or not.");
    py::class_<EngineHandle, std::shared_ptr<EngineHandle>>(
        m, "Engine",
        "The Vulkan device vkmorph renders with: its own instance and device. validation: VK_LAYER_KHRONOS_"
        "validation with synchronization validation (messages are counted, see validationMessages, and printed to "
        "stderr); device: an index (as listDevices() numbers them) or part of a name, '' for the best device; "
        "pipelineCacheDirectory: where compiled pipelines are kept between runs (None: nowhere).")
        .def(py::init([](bool validation, const std::string& device,
                         const std::optional<std::filesystem::path>& pipelineCacheDirectory) {
                 DeviceOptions options{.validation = validation,
                                       .device = device,
                                       .pipelineCacheDirectory = pipelineCacheDirectory.value_or("")};
                 py::gil_scoped_release release;
                 return std::make_shared<EngineHandle>(options);
             }),
             py::kw_only(), py::arg("validation") = false, py::arg("device") = "",
             py::arg("pipelineCacheDirectory") = py::none())
        .def("device", [](const EngineHandle& e) { return e.engine.device(); }, "The device, described.")
        .def("deviceName", [](const EngineHandle& e) { return e.engine.deviceName(); }, "The device's name.")
        .def("validationMessages", [](const EngineHandle& e) { return e.engine.validationMessages(); },
             "Validation messages (warnings and errors) so far; 0 without validation.")
        .def("__repr__", [](const EngineHandle& e) { return "<vkmorph.Engine on " + e.engine.deviceName() + ">"; });
}

void bindMorph(py::module_& m) {
    py::class_<Morph>(m, "Morph",
                      "A morph through keyframes A -> B -> C ..., built once on the CPU: alignment and, between "
                      "meshes of different topology, the correspondence. One parameter t in 0..1 runs over all "
                      "segments, eased within each (MorphSettings.easing); t = k / segments is keyframe k exactly.")
        .def(py::init([](std::vector<Mesh> keyframes, const MorphSettings& settings, py::object progress) {
                 MorphProgressFn report;
                 if (!progress.is_none())
                     report = [progress](const MorphProgress& p) {
                         py::gil_scoped_acquire gil;
                         progress(p.segment, p.segments, p.stage, p.fraction);
                     };
                 py::gil_scoped_release unlocked;
                 return Morph(std::move(keyframes), settings, report);
             }),
             py::arg("keyframes"), py::arg("settings") = MorphSettings{}, py::arg("progress") = py::none(),
             "progress, when given, is called as progress(segment, segments, stage, fraction) at each stage of the "
             "build.")
        .def_static("blendShapes", &Morph::blendShapes, py::arg("base"), py::arg("targets"),
                    py::call_guard<py::gil_scoped_release>(),
                    "Blend shapes (the glTF model): a base and 1 to 7 targets of the same vertex count, rendered "
                    "with Renderer.render(weights) as p = base + sum_k weights[k] * (target_k - base); render(t) "
                    "morphs from the base to the first target.")
        .def("segmentCount", &Morph::segmentCount, "Segments: keyframes - 1, or as many as keyframes with loop.")
        .def("keyframeCount", &Morph::keyframeCount)
        .def("keyframeSource", &Morph::keyframeSource, py::arg("keyframe"), "Keyframe k's file or name.")
        .def("report", &Morph::report, py::arg("segment"), "How segment i's correspondence was made.")
        .def("fidelity", &Morph::fidelity, py::arg("segment"), py::call_guard<py::gil_scoped_release>(),
             "How close segment i's ends are to its keyframes (samples both surfaces densely: seconds on large "
             "meshes).")
        .def("segmentStart", &Morph::segmentStart, py::arg("segment"),
             "The shared mesh segment i morphs, at its start (t = 0).")
        .def("segmentEnd", &Morph::segmentEnd, py::arg("segment"), "The same at its end (t = 1).")
        .def(
            "geometry",
            [](const Morph& morph, EngineHandle& engine, double t) {
                return onDevice(engine, [&] { return morph.geometry(engine.engine, t); });
            },
            py::arg("engine"), py::arg("t"),
            "The morphed geometry at t as the device's morph pass computes it (in the aligned keyframes' space, "
            "before any render transform): what a frame at t draws.");

    m.def("locate", &locate, py::arg("morph"), py::arg("t"),
          "Which segment t falls in and where in it (eased): the one mapping every frame uses.");
    m.def("sequenceTimes", &sequenceTimes, py::arg("morph"), py::arg("frames"), py::arg("hold") = 0,
          "The t of each frame of a sequence of `frames` frames that shows each keyframe for `hold` frames and "
          "spreads the rest evenly over the segments.");
}

void bindRenderer(py::module_& m) {
    py::class_<FrameIterator>(m, "FrameIterator", "Frames (H x W x 4 uint8 arrays) in order; see Renderer.frames.")
        .def("__iter__", [](py::object self) { return self; })
        .def("__next__", &FrameIterator::take)
        .def("__len__", [](const FrameIterator& it) { return it.times.size() - it.next + it.ready.size(); });

    py::class_<RendererHandle>(m, "Renderer",
                               "Renders frames of a morph. Everything a frame needs is created here, once. Usage "
                               "Errors name the setting (e.g. 'edgeWidth') for values the meshes or the device "
                               "cannot honour.")
        .def(py::init([](std::shared_ptr<EngineHandle> engine, const Morph& morph, const RenderSettings& settings) {
                 return onDevice(*engine, [&] { return std::make_unique<RendererHandle>(engine, morph, settings); });
             }),
             py::arg("engine"), py::arg("morph"), py::arg("settings") = RenderSettings{})
        .def(
            "render",
            [](RendererHandle& self, double t) {
                return frameArray(onDevice(*self.engine, [&] {
                    RgbaImage frame;
                    self.renderer->render(t, frame);
                    return frame;
                }));
            },
            py::arg("t"),
            "The frame at t in 0..1 over the whole morph, as an H x W x 4 uint8 array (RGBA, rows top to bottom) "
            "that owns the pixels; waits for the device.")
        .def(
            "render",
            [](RendererHandle& self, const std::vector<float>& weights) {
                return frameArray(onDevice(*self.engine, [&] { return self.renderer->render(std::span(weights)); }));
            },
            py::arg("weights"), "Blend shapes: one weight per target (see Morph.blendShapes), any values.")
        .def(
            "frames",
            [](const py::object& self, std::vector<double> times) {
                FrameIterator it;
                it.owner = self;
                it.handle = &self.cast<RendererHandle&>();
                it.times = std::move(times);
                return it;
            },
            py::arg("times"),
            "An iterator over the frames at times[0], times[1], ... (e.g. sequenceTimes(morph, 30)), drawn through "
            "the library's pipeline a few frames at a time.")
        .def(
            "renderFrames",
            [](RendererHandle& self, const std::vector<double>& times, const py::function& take) {
                onDevice(*self.engine, [&] {
                    self.renderer->renderFrames(times, [&take](std::size_t i, const RgbaImage& frame) {
                        py::gil_scoped_acquire acquire;
                        take(i, frameArray(RgbaImage(frame)));
                    });
                });
            },
            py::arg("times"), py::arg("take"),
            "Frames at times[0], times[1], ... through a pipeline (the device draws the next frames while `take` "
            "has the last one); take(i, frame) gets them in order. When take raises, the frames in flight are "
            "dropped and the exception goes on.")
        .def(
            "renderMeasured",
            [](RendererHandle& self, double t) {
                RgbaImage frame;
                FrameTimings timings = onDevice(*self.engine, [&] { return self.renderer->renderMeasured(t, frame); });
                return py::make_tuple(frameArray(std::move(frame)), timings);
            },
            py::arg("t"), "The frame at t and its FrameTimings, measured per stage (for benchmarks).");
}

void bindWriter(py::module_& m) {
    py::class_<FrameWriter>(m, "FrameWriter",
                            "Writes frames 0 .. frameCount - 1 as the OutputSettings say. Everything is checked in "
                            "the constructor and nothing is written before the first frame; files are written "
                            "atomically. A stream ('-') goes to the process's standard output.")
        .def(py::init<const OutputSettings&>(), py::arg("settings"))
        .def(
            "write",
            [](FrameWriter& writer, std::uint32_t index, const py::handle& frame) {
                RgbaImage image = imageFromArray(frame, "frame");
                py::gil_scoped_release release;
                writer.write(index, image);
            },
            py::arg("index"), py::arg("frame"), "Frame `index` (H x W x 4 uint8, copied).")
        .def("finish", &FrameWriter::finish, py::call_guard<py::gil_scoped_release>(),
             "After the last frame: flushes a stream, writes the sheet.")
        .def("describe", &FrameWriter::describe, "What was written, e.g. 'out/frame_0000.png .. frame_0029.png'.");
}

} // namespace

py::array frameArray(RgbaImage&& image) {
    auto owned = std::make_unique<RgbaImage>(std::move(image));
    const auto width = py::ssize_t(owned->width), height = py::ssize_t(owned->height);
    std::uint8_t* pixels = owned->pixels.data();
    py::capsule owner(owned.get(), [](void* p) { delete static_cast<RgbaImage*>(p); });
    owned.release(); // the capsule has it
    return py::array_t<std::uint8_t>({height, width, py::ssize_t(4)}, {width * 4, py::ssize_t(4), py::ssize_t(1)},
                                     pixels, owner);
}

RgbaImage imageFromArray(const py::handle& given, const char* argument) {
    if (!py::isinstance<py::array>(given)) argumentError(argument, "needs an H x W x 4 uint8 numpy array");
    auto a = py::reinterpret_borrow<py::array>(given);
    if (a.ndim() != 3 || a.shape(2) != 4 || a.shape(0) == 0 || a.shape(1) == 0)
        argumentError(argument, "needs an H x W x 4 array, not one of shape " + shapeOf(a));
    if (!a.dtype().is(py::dtype::of<std::uint8_t>()))
        argumentError(argument, "has dtype " + dtypeOf(a) + ", not uint8");
    if (a.shape(0) > py::ssize_t(UINT32_MAX) || a.shape(1) > py::ssize_t(UINT32_MAX))
        argumentError(argument, "is too large");
    auto pixels = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(a);
    RgbaImage image{.width = std::uint32_t(a.shape(1)), .height = std::uint32_t(a.shape(0)), .pixels = {}};
    image.pixels.assign(pixels.data(), pixels.data() + pixels.size());
    return image;
}

void bindObjects(py::module_& m) {
    bindMesh(m);
    bindDevice(m);
    bindMorph(m);
    bindRenderer(m);
    bindWriter(m);
}

} // namespace vkmorph::python
