// The settings and the results of <vkmorph/vkmorph.hpp> as Python classes: the same names and fields as in C++
// (so that an Error's `setting` names the field as it was set), keyword constructors, enums that also take their
// names as strings.
#include <algorithm>
#include <cctype>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/operators.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "python/bindings.h"

namespace vkmorph::python {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

// An enum whose members are also given by name, case-insensitively ("flat", "Flat"); a trailing '_' (None_, the
// name Python allows for C++'s None) is optional.
template <class E> class Enum {
public:
    Enum(py::module_& m, const char* name, const char* doc) : enum_(m, name, doc), name_(name) {}
    Enum& value(const char* name, E value) {
        enum_.value(name, value);
        std::string key = lower(name);
        if (!key.empty() && key.back() == '_') key.pop_back();
        names_.emplace_back(key, value);
        return *this;
    }
    void finish() {
        auto names = names_;
        std::string type = name_;
        enum_.def(py::init([names, type](const std::string& given) {
                      std::string key = lower(given);
                      if (!key.empty() && key.back() == '_') key.pop_back();
                      std::string known;
                      for (const auto& [name, value] : names) {
                          if (name == key) return value;
                          known += (known.empty() ? "" : ", ") + name;
                      }
                      throw Error(ErrorKind::Usage, type, "'" + given + "' is not one of " + known);
                  }),
                  py::arg("name"));
        py::implicitly_convertible<py::str, E>();
    }

private:
    py::enum_<E> enum_;
    std::string name_;
    std::vector<std::pair<std::string, E>> names_;
};

// A settings or result struct: fields read-write (settings) or read-only (results), a keyword constructor that
// names an unknown or ill-typed field, a dict converts to it implicitly, and a repr listing the fields.
template <class T> class Struct {
public:
    Struct(py::module_& m, const char* name, const char* doc) : class_(m, name, doc), name_(name) {}
    template <class M> Struct& field(const char* name, M T::*member, const char* doc) {
        class_.def_readwrite(name, member, doc);
        fields_->push_back(name);
        return *this;
    }
    template <class M> Struct& result(const char* name, M T::*member, const char* doc) {
        class_.def_readonly(name, member, doc);
        fields_->push_back(name);
        return *this;
    }
    py::class_<T>& cls() { return class_; }
    // Settings: constructible from keywords or a dict.
    Struct& settings() {
        auto fields = fields_;
        std::string type = name_;
        auto build = [fields, type](const py::dict& given) {
            T value;
            py::object view = py::cast(&value, py::return_value_policy::reference);
            for (const auto& [key, item] : given) {
                std::string name = py::str(key);
                if (std::find(fields->begin(), fields->end(), name) == fields->end())
                    throw Error(ErrorKind::Usage, name, type + " has no field '" + name + "'");
                try {
                    view.attr(key) = item;
                } catch (py::error_already_set& e) {
                    if (!e.matches(PyExc_TypeError)) throw;
                    throw Error(ErrorKind::Usage, name,
                                "cannot be " + std::string(py::repr(item)) + " (" +
                                    std::string(py::str(item.get_type().attr("__name__"))) + ")");
                }
            }
            return value;
        };
        class_.def(py::init([build](const py::kwargs& kwargs) { return build(kwargs); }));
        class_.def(py::init([build](const py::dict& fields) { return build(fields); }), py::arg("fields"));
        py::implicitly_convertible<py::dict, T>();
        return *this;
    }
    void finish() {
        auto fields = fields_;
        std::string type = name_;
        class_.def("__repr__", [fields, type](const py::object& self) {
            std::string out = type + "(";
            for (std::size_t i = 0; i < fields->size(); ++i)
                out += (i ? ", " : "") + (*fields)[i] + "=" + std::string(py::repr(self.attr((*fields)[i].c_str())));
            return out + ")";
        });
    }

private:
    py::class_<T> class_;
    std::string name_;
    std::shared_ptr<std::vector<std::string>> fields_ = std::make_shared<std::vector<std::string>>();
};

// Vec3 and Color also from a sequence of numbers: (x, y, z), (r, g, b) or (r, g, b, a).
std::vector<float> numbers(const py::sequence& s, std::size_t least, std::size_t most, const char* type) {
    if (py::isinstance<py::str>(s) || s.size() < least || s.size() > most)
        throw Error(ErrorKind::Usage, type,
                    "needs " + std::to_string(least) + (least == most ? "" : " or " + std::to_string(most)) +
                        " numbers, not " + std::string(py::repr(s)));
    std::vector<float> out;
    for (const auto& item : s) out.push_back(item.cast<float>());
    return out;
}

void bindEnums(py::module_& m) {
    Enum<ErrorKind>(m, "ErrorKind", "What an Error was about: the input, the usage, the device or anything else.")
        .value("Input", ErrorKind::Input)
        .value("Usage", ErrorKind::Usage)
        .value("Device", ErrorKind::Device)
        .value("Runtime", ErrorKind::Runtime)
        .finish();
    Enum<Alignment>(m, "Alignment", "Putting the keyframes in a common frame before a morph.")
        .value("None_", Alignment::None)
        .value("Center", Alignment::Center)
        .value("Bounds", Alignment::Bounds)
        .value("Principal", Alignment::Principal)
        .finish();
    Enum<CorrespondenceMethod>(m, "CorrespondenceMethod",
                               "How two keyframes of different topology are made into one mesh in two shapes.")
        .value("Auto", CorrespondenceMethod::Auto)
        .value("VertexByVertex", CorrespondenceMethod::VertexByVertex)
        .value("Index", CorrespondenceMethod::Index)
        .value("Project", CorrespondenceMethod::Project)
        .value("TwoWay", CorrespondenceMethod::TwoWay)
        .value("Sphere", CorrespondenceMethod::Sphere)
        .value("Volume", CorrespondenceMethod::Volume)
        .finish();
    Enum<NormalMode>(m, "NormalMode", "Which normals a frame is shaded with.")
        .value("Auto", NormalMode::Auto)
        .value("Recompute", NormalMode::Recompute)
        .value("Lerp", NormalMode::Lerp)
        .finish();
    Enum<SweepAxis>(m, "SweepAxis", "The morph travels across the model along an axis.")
        .value("None_", SweepAxis::None)
        .value("X", SweepAxis::X)
        .value("Y", SweepAxis::Y)
        .value("Z", SweepAxis::Z)
        .value("NegX", SweepAxis::NegX)
        .value("NegY", SweepAxis::NegY)
        .value("NegZ", SweepAxis::NegZ)
        .finish();
    Enum<Easing>(m, "Easing", "How the morph parameter moves between two keyframes.")
        .value("Linear", Easing::Linear)
        .value("Smoothstep", Easing::Smoothstep)
        .value("QuadInOut", Easing::QuadInOut)
        .value("CubicInOut", Easing::CubicInOut)
        .value("SineInOut", Easing::SineInOut)
        .finish();
    Enum<Shading>(m, "Shading", "Gouraud, flat or Phong shading.")
        .value("Gouraud", Shading::Gouraud)
        .value("Flat", Shading::Flat)
        .value("Phong", Shading::Phong)
        .finish();
    Enum<EdgeStyle>(m, "EdgeStyle", "Solid or dotted edges.")
        .value("Solid", EdgeStyle::Solid)
        .value("Dotted", EdgeStyle::Dotted)
        .finish();
    Enum<VertexShape>(m, "VertexShape", "The vertex markers' shape.")
        .value("None_", VertexShape::None)
        .value("Circle", VertexShape::Circle)
        .value("Square", VertexShape::Square)
        .finish();
    Enum<Projection>(m, "Projection", "Orthographic or perspective camera.")
        .value("Orthographic", Projection::Orthographic)
        .value("Perspective", Projection::Perspective)
        .finish();
    Enum<Switch>(m, "Switch", "A choice the renderer makes by itself unless told.")
        .value("Auto", Switch::Auto)
        .value("Off", Switch::Off)
        .value("On", Switch::On)
        .finish();
    Enum<RasterPath>(m, "RasterPath", "What rasterises the edges and vertex markers.")
        .value("Auto", RasterPath::Auto)
        .value("Graphics", RasterPath::Graphics)
        .value("Compute", RasterPath::Compute)
        .finish();
}

void bindGeometryValues(py::module_& m) {
    Struct<Vec3> vec3(m, "Vec3", "x, y, z; also given as a sequence of three numbers.");
    vec3.field("x", &Vec3::x, "").field("y", &Vec3::y, "").field("z", &Vec3::z, "");
    vec3.cls()
        .def(py::init<>())
        .def(py::init([](float x, float y, float z) { return Vec3{x, y, z}; }), py::arg("x"), py::arg("y"),
             py::arg("z"))
        .def(py::init([](const py::sequence& s) {
                 std::vector<float> v = numbers(s, 3, 3, "Vec3");
                 return Vec3{v[0], v[1], v[2]};
             }),
             py::arg("xyz"))
        .def(py::self == py::self);
    py::implicitly_convertible<py::sequence, Vec3>();
    vec3.finish();

    Struct<Color> color(m, "Color", "Linear 0..1 components; alpha 1 is opaque. Also a sequence (r, g, b[, a]).");
    color.field("r", &Color::r, "").field("g", &Color::g, "").field("b", &Color::b, "").field("a", &Color::a, "");
    color.cls()
        .def(py::init<>())
        .def(py::init([](float r, float g, float b, float a) { return Color{r, g, b, a}; }), py::arg("r"),
             py::arg("g"), py::arg("b"), py::arg("a") = 1.0f)
        .def(py::init([](const py::sequence& s) {
                 std::vector<float> v = numbers(s, 3, 4, "Color");
                 return Color{v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f};
             }),
             py::arg("rgba"))
        .def(py::self == py::self);
    py::implicitly_convertible<py::sequence, Color>();
    color.finish();

    Struct<Box> box(m, "Box", "An axis-aligned box.");
    box.field("min", &Box::min, "").field("max", &Box::max, "");
    box.cls().def(py::init([](Vec3 min, Vec3 max) { return Box{min, max}; }), py::arg("min"), py::arg("max"));
    box.settings().finish();

    Struct<Transform> transform(m, "Transform",
                                "Translate, rotate and scale: scale, then rotate (about x, then y, then z), both "
                                "about a pivot, then translate.");
    transform.field("translate", &Transform::translate, "")
        .field("rotateDegrees", &Transform::rotateDegrees, "")
        .field("scale", &Transform::scale, "");
    transform.settings().finish();
}

void bindSettings(py::module_& m) {
    Struct<MorphSettings> morph(m, "MorphSettings", "How a morph is built and timed.");
    morph.field("align", &MorphSettings::align, "Putting the keyframes in a common frame (default Bounds).")
        .field("correspondence", &MorphSettings::correspondence, "How keyframes of different topology are matched.")
        .field("normals", &MorphSettings::normals, "Which normals a frame is shaded with.")
        .field("sweep", &MorphSettings::sweep, "The morph travels across the model along an axis.")
        .field("sweepSoftness", &MorphSettings::sweepSoftness,
               "Width of the sweep's front, a fraction of the morph, in (0, 10].")
        .field("grid", &MorphSettings::grid,
               "The volume correspondence's samples along the longest axis, 16..512, or 0 (the default): automatic, "
               "128, or 192 or 256 where the fields miss 0.5 % of a closed keyframe's diagonal.")
        .field("weightMap", &MorphSettings::weightMap,
               "When each vertex morphs: one value in 0..1 per vertex of every segment's shared mesh (0 first, 1 "
               "last); empty: every vertex at once. Not together with a sweep.")
        .field("easing", &MorphSettings::easing, "How t moves within each segment.")
        .field("loop", &MorphSettings::loop, "A last segment from the last keyframe back to the first.");
    morph.settings().finish();

    Struct<RenderModes> modes(m, "RenderModes",
                              "What is drawn. Any combination; hiddenLine draws the surface into the depth buffer "
                              "only, so only the visible edges show.");
    modes.field("surface", &RenderModes::surface, "")
        .field("wire", &RenderModes::wire, "")
        .field("points", &RenderModes::points, "")
        .field("hiddenLine", &RenderModes::hiddenLine, "");
    modes.settings().finish();

    Struct<ViewAngles> view(m, "ViewAngles", "The default camera direction.");
    view.field("yawDegrees", &ViewAngles::yawDegrees, "Turn about the vertical (y) axis; 0 looks along -z.")
        .field("pitchDegrees", &ViewAngles::pitchDegrees, "Look down from above.");
    view.settings().finish();

    Struct<CameraSettings> camera(m, "CameraSettings", "The camera.");
    camera.field("projection", &CameraSettings::projection, "")
        .field("eye", &CameraSettings::eye,
               "World position looking at the centre of the bounds; None: from `view`.")
        .field("view", &CameraSettings::view, "")
        .field("fovDegrees", &CameraSettings::fovDegrees,
               "Perspective: the field of view across the smaller side of the frame, in (0, 180).")
        .field("orbitDegrees", &CameraSettings::orbitDegrees,
               "A turntable: the camera turns this far about the vertical axis over the sequence.");
    camera.settings().finish();

    Struct<LightSettings> light(m, "LightSettings", "The point light.");
    light.field("position", &LightSettings::position,
                "Offset from the centre of the bounds in bounding-sphere radii, world axes; None: above, left of "
                "and in front of the camera.")
        .field("color", &LightSettings::color, "")
        .field("intensity", &LightSettings::intensity, "Diffuse, >= 0.")
        .field("ambient", &LightSettings::ambient, ">= 0.");
    light.settings().finish();

    Struct<RasterSettings> raster(m, "RasterSettings",
                                  "How the device does the work. Every choice draws the same picture.");
    raster.field("path", &RasterSettings::path,
                 "Edges and markers by the graphics pipeline or compute shaders (1-pixel solid edges, markers up to "
                 "16 px, no MSAA); Auto: by device and density.")
        .field("computeCull", &RasterSettings::computeCull,
                 "The compute pass that drops triangles which cannot cover a pixel centre. Auto: on above 2 "
                 "triangles per pixel.")
        .field("cullCapacity", &RasterSettings::cullCapacity, "Triangles the cull pass's list holds; 0: default.")
        .field("backFaceCulling", &RasterSettings::backFaceCulling, "")
        .field("lineEdges", &RasterSettings::lineEdges, "1-pixel solid edges as Vulkan lines (False: as quads).")
        .field("vertexCacheOrder", &RasterSettings::vertexCacheOrder, "");
    raster.settings().finish();

    Struct<RenderSettings> render(m, "RenderSettings", "Everything about the frames; the defaults are the CLI's.");
    render.field("width", &RenderSettings::width, "")
        .field("height", &RenderSettings::height, "")
        .field("samples", &RenderSettings::samples, "MSAA samples per pixel (1, 2, 4, 8 as the device allows).")
        .field("modes", &RenderSettings::modes, "")
        .field("shading", &RenderSettings::shading, "")
        .field("baseColor", &RenderSettings::baseColor, "")
        .field("vertexColors", &RenderSettings::vertexColors, "Use the mesh's per-vertex colours when it has them.")
        .field("edgeWidth", &RenderSettings::edgeWidth, "Pixels, in (0, 64].")
        .field("edgeStyle", &RenderSettings::edgeStyle, "")
        .field("edgeColor", &RenderSettings::edgeColor,
               "None: dark over a surface, light over the background.")
        .field("vertexShape", &RenderSettings::vertexShape, "")
        .field("vertexSize", &RenderSettings::vertexSize, "Pixels across, in (0, 256].")
        .field("vertexColor", &RenderSettings::vertexColor, "")
        .field("background", &RenderSettings::background, "Alpha 0 for a transparent background.")
        .field("scene", &RenderSettings::scene, "Applied to the whole morph, about the centre of its bounds.")
        .field("models", &RenderSettings::models,
               "Keyframe k's transform, each about its own centre (a list: assign a new one to change it).")
        .field("camera", &RenderSettings::camera, "")
        .field("light", &RenderSettings::light, "")
        .field("fitBounds", &RenderSettings::fitBounds,
               "The bounds the camera is fitted to; None: those of every frame of the morph.")
        .field("raster", &RenderSettings::raster, "");
    render.settings().finish();

    Struct<OutputSettings> output(m, "OutputSettings",
                                  "Where a FrameWriter's frames go: numbered PNG files, one PNG, a Y4M or raw RGBA "
                                  "stream ('-', stdout), a contact sheet, or a sheet beside one of the others.");
    output.field("out", &OutputSettings::out,
                 "'DIR/'; a pattern 'out/f_%04d.png'; 'frame.png' for one frame; '-' for a stream; '': none.")
        .field("format", &OutputSettings::format, "'auto', 'png', 'y4m' or 'rgba' (the last two for '-').")
        .field("sheet", &OutputSettings::sheet, "A contact sheet PNG written at the end; '': none.")
        .field("sheetColumns", &OutputSettings::sheetColumns, "0: about the square root of the tile count.")
        .field("frameCount", &OutputSettings::frameCount, "At least 1.")
        .field("width", &OutputSettings::width, "Of every frame.")
        .field("height", &OutputSettings::height, "")
        .field("fps", &OutputSettings::fps, "Of a Y4M stream, > 0, at most 1000.")
        .field("encoderThreads", &OutputSettings::encoderThreads,
               "Threads that encode PNG frames while the next are drawn (0: on the calling thread).");
    output.settings().finish();
}

void bindResults(py::module_& m) {
    Struct<CorrespondenceReport> report(m, "CorrespondenceReport", "How one segment's correspondence was made.");
    report.result("method", &CorrespondenceReport::method, "The method used (never Auto).")
        .result("description", &CorrespondenceReport::description, "What was done, in words.")
        .result("sphereRefusal", &CorrespondenceReport::sphereRefusal,
                "Why the sphere map was not used, where Auto or Sphere fell back to TwoWay.")
        .result("vertices", &CorrespondenceReport::vertices, "Of the shared mesh the device morphs.")
        .result("triangles", &CorrespondenceReport::triangles, "")
        .result("tornEdges", &CorrespondenceReport::tornEdges, "Edges cut open where the map jumps.")
        .result("edgesLeftOff", &CorrespondenceReport::edgesLeftOff, "Edges left off at the refinement limit.")
        .result("seconds", &CorrespondenceReport::seconds, "How long building it took.")
        .result("volumeGridX", &CorrespondenceReport::volumeGridX,
                "A volume's grid: samples along x (0 for the other methods).")
        .result("volumeGridY", &CorrespondenceReport::volumeGridY, "Along y.")
        .result("volumeGridZ", &CorrespondenceReport::volumeGridZ, "Along z.")
        .result("volumeGrid", &CorrespondenceReport::volumeGrid,
                "A volume's samples along the longest axis, as asked or as the automatic grid chose.")
        .result("volumeGridAutomatic", &CorrespondenceReport::volumeGridAutomatic, "Chosen by the automatic rule.")
        .result("volumeGridSteppedUp", &CorrespondenceReport::volumeGridSteppedUp,
                "Finer than 128: a closed keyframe's fields missed the goal there.")
        .result("volumeGridMet", &CorrespondenceReport::volumeGridMet,
                "The automatic grid's fields within the goal of every closed keyframe.")
        .result("volumeFieldStart", &CorrespondenceReport::volumeFieldStart,
                "What the automatic grid measured: the fields' surface at t = 0 against a closed start keyframe it "
                "missed the goal of, as Fidelity.start; None otherwise (met: proven, not measured further).")
        .result("volumeFieldEnd", &CorrespondenceReport::volumeFieldEnd, "The same at t = 1 against the end keyframe.")
        .result("volumeGridReason", &CorrespondenceReport::volumeGridReason, "The grid and why, in words.");
    report.finish();

    Struct<Fidelity> fidelity(m, "Fidelity",
                              "Symmetric Hausdorff distance of a segment's ends to its keyframes, each as a "
                              "fraction of the keyframe's bounding-box diagonal.");
    fidelity.result("start", &Fidelity::start, "").result("end", &Fidelity::end, "");
    fidelity.result("middleVolume", &Fidelity::middleVolume,
                    "A volumetric morph: the volume enclosed at t = 1/2 over the mean of its ends'.");
    fidelity.finish();

    Struct<GltfTargetReport> gltfTarget(m, "GltfTargetReport", "One morph target a glTF export wrote.");
    gltfTarget.result("name", &GltfTargetReport::name, "Its keyframe's file stem.")
        .result("keyframe", &GltfTargetReport::keyframe, "The keyframe it reaches.")
        .result("carried", &GltfTargetReport::carried,
                "Located through later segments' shared meshes (keyframes of other topologies).")
        .result("fidelity", &GltfTargetReport::fidelity,
                "Carried targets: symmetric Hausdorff distance to the keyframe as a fraction of its diagonal; else 0.");
    gltfTarget.finish();
    Struct<GltfMorphReport> gltfReport(m, "GltfMorphReport", "What saveGltf wrote for a morph.");
    gltfReport.result("targets", &GltfMorphReport::targets, "One GltfTargetReport per morph target, in order.");
    gltfReport.finish();

    Struct<MorphPosition> position(m, "MorphPosition", "Which segment t falls in and where in it (eased).");
    position.result("segment", &MorphPosition::segment, "")
        .result("local", &MorphPosition::local, "Eased: 0 is the segment's start keyframe, 1 its end.");
    position.finish();

    Struct<FrameTimings> timings(m, "FrameTimings", "One frame measured stage by stage on the device.");
    timings.result("morphMs", &FrameTimings::morphMs, "")
        .result("cullMs", &FrameTimings::cullMs, "0 without a cull pass.")
        .result("rasterMs", &FrameTimings::rasterMs, "")
        .result("readbackMs", &FrameTimings::readbackMs, "")
        .result("triangles", &FrameTimings::triangles, "Surface triangles.")
        .result("trianglesKept", &FrameTimings::trianglesKept, "Those the cull pass kept.")
        .result("culled", &FrameTimings::culled, "The surface went through the cull pass.")
        .result("morphBytesPerVertex", &FrameTimings::morphBytesPerVertex, "");
    timings.finish();

    Struct<DeviceDescription> device(m, "DeviceDescription", "A Vulkan device of this machine.");
    device.result("index", &DeviceDescription::index, "As listDevices() numbers them.")
        .result("name", &DeviceDescription::name, "")
        .result("type", &DeviceDescription::type, "'discrete', 'integrated', 'virtual', 'cpu' or 'other'.")
        .result("driver", &DeviceDescription::driver, "")
        .result("apiVersion", &DeviceDescription::apiVersion, "")
        .result("usable", &DeviceDescription::usable, "")
        .result("whyNotUsable", &DeviceDescription::whyNotUsable, "");
    device.finish();
}

} // namespace

void bindValues(py::module_& m) {
    bindEnums(m);
    bindGeometryValues(m);
    bindSettings(m);
    bindResults(m);
}

} // namespace vkmorph::python
