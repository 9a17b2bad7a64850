// vkmorph: a headless Vulkan renderer that morphs 3D models. The library's one public header.
//
//     vkmorph::Engine engine;                                   // its own Vulkan device (or the application's)
//     vkmorph::Morph morph({vkmorph::loadMesh("a.obj"), vkmorph::loadMesh("b.obj")});
//     vkmorph::Renderer renderer(engine, morph, {.width = 640, .height = 480});
//     vkmorph::RgbaImage frame = renderer.render(0.5);          // pixels in host memory
//
// Everything is typed settings (core/settings.h, carried inline in the installed header) and results as structs.
// Errors are exceptions of one type, vkmorph::Error: kind() says whether the input, the usage or the device was at
// fault, setting() names the settings field a bad value was given for, vkResult() carries the VkResult of a device
// error. Nothing here exposes vkmorph's internal Vulkan wrappers: the only Vulkan types are the application's own
// handles. The library reads no environment variables and writes nothing it was not asked to.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/error.h"
#include "core/image.h"
#include "core/report.h"
#include "core/settings.h"

#define VKMORPH_VERSION_MAJOR 0
#define VKMORPH_VERSION_MINOR 1
#define VKMORPH_VERSION_PATCH 0

namespace vkmorph {

struct MeshData;

// "0.1.0": the version of the library linked in (the macros above are the version compiled against).
VKMORPH_API const char* version();

// --- Meshes ------------------------------------------------------------------------------------------------------

// A glTF file's morph targets and animations (Mesh::targets, MeshInfo).
struct MorphTargetInfo {
    std::string name;       // from the mesh's extras.targetNames, else "target K"
    float defaultWeight = 0; // the node's weights, else the mesh's, else 0
};
struct AnimationInfo {
    std::string name;       // the file's, else "animation K"
    std::size_t channels = 0;
    bool movesWeights = false; // has a weights channel for the morphed mesh
    std::string interpolation; // of that channel: "LINEAR", "STEP", "CUBICSPLINE"
    double duration = 0;    // seconds, its last keyframe
    std::size_t keyframes = 0;
};
struct SceneMeshInfo {
    std::string name;
    std::size_t instances = 0, primitives = 0, targets = 0;
};

// Counts and topology of a mesh, as `vkmorph info` prints them.
struct MeshInfo {
    std::string source;
    std::string format; // "OBJ", "PLY", "STL", "OFF", "glTF", "glTF binary (GLB)"; empty for meshes not from a file
    std::size_t vertices = 0, triangles = 0, edges = 0, points = 0;
    bool normalsFromFile = false, texcoords = false, colors = false;
    Box bounds;
    float diagonal = 0.0f;
    std::size_t components = 0, boundaryEdges = 0, nonManifoldEdges = 0, nonManifoldVertices = 0;
    std::size_t degenerateFaces = 0, looseVertices = 0;
    long eulerCharacteristic = 0;
    int genus = -1; // -1: undefined (not a closed, consistently wound manifold)
    std::vector<std::string> warnings; // from loading, e.g. a missing material file
    // glTF only: the file's meshes, the morph targets of the morphed one, and its animations.
    std::vector<SceneMeshInfo> sceneMeshes;
    std::vector<MorphTargetInfo> targets;
    std::vector<AnimationInfo> animations;
};

// A triangle mesh: vertices (positions, unit normals, optional colours and texture coordinates) and triangles,
// plus the edges and points to draw. Immutable and cheap to copy (copies share the data).
class VKMORPH_API Mesh {
public:
    // A mesh file, validated (errors name the file and line): OBJ, PLY (ASCII or binary), STL (ASCII or binary),
    // OFF, glTF 2.0 (.gltf, .glb: every primitive of the default scene, placed by its nodes). The format is found
    // from the content where it says, else from the extension; a file of none of these is an Input error.
    static Mesh load(const std::filesystem::path& path);
    // The same from bytes in memory; `name` (its extension too) is what detection and messages use. A glTF must
    // hold its buffers (a .glb, or data: URIs).
    static Mesh parse(std::span<const std::uint8_t> bytes, const std::string& name);
    // From memory: `positions` x y z per vertex, `triangles` three vertex indices each (counter-clockwise seen from
    // outside), `normals` x y z per vertex or nothing (then computed, area-weighted). An Input Error for sizes that
    // do not match, indices out of range or coordinates that are not finite.
    static Mesh fromArrays(std::span<const float> positions, std::span<const std::uint32_t> triangles,
                           std::span<const float> normals = {}, const std::string& name = "mesh from memory");
    // The built-in demo shapes (a sphere and a rounded cube), and the benchmark's sphere and rounded cube of about
    // `vertices` vertices each, corresponding vertex by vertex (the cube carries positions and normals only: a
    // blend-shape target of the sphere, see Morph::blendShapes).
    static Mesh demoSphere();
    static Mesh demoCube();
    static std::pair<Mesh, Mesh> generatedPair(std::size_t vertices, bool withEdges = true);

    Mesh(); // empty
    const std::string& source() const;
    // How long each stage of loading it took ("read", "parse (fast reader)", "triangles and unique edges", ...);
    // empty for a mesh not loaded from a file.
    const std::vector<StageTime>& loadStages() const;
    // What loading it found worth a warning (a missing material file, ...), as info().warnings, without info()'s
    // analysis of the whole mesh.
    const std::vector<std::string>& warnings() const;
    std::size_t vertexCount() const;
    std::size_t triangleCount() const;
    std::size_t edgeCount() const; // drawn in the wire modes
    std::span<const float> positions() const;          // 3 per vertex
    std::span<const float> normals() const;            // 3 per vertex
    std::span<const std::uint32_t> triangles() const;  // 3 per triangle
    // Counts, bounds, components, boundaries and genus (sorts the edges: linear-logarithmic in the size).
    MeshInfo info() const;
    // glTF morph targets (0 for other formats): the mesh with target k's deltas added in full, and the weights
    // of `animation` (index) at `seconds` as its sampler interpolates them (clamped to its keyframes).
    std::size_t targetCount() const;
    Mesh target(std::size_t k) const;
    std::vector<float> defaultWeights() const;
    std::vector<float> animationWeights(std::size_t animation, double seconds) const;

    explicit Mesh(std::shared_ptr<MeshData> data);
    const MeshData& data() const;

private:
    friend class Morph;
    std::shared_ptr<MeshData> data_;
};

// Shorthands of Mesh::load and Mesh::fromArrays.
VKMORPH_API Mesh loadMesh(const std::filesystem::path& path);
VKMORPH_API Mesh meshFromArrays(std::span<const float> positions, std::span<const std::uint32_t> triangles,
                                std::span<const float> normals = {}, const std::string& name = "mesh from memory");

// Geometry as plain arrays: the morph at some t, or one end of a correspondence.
struct Geometry {
    std::vector<float> positions;          // 3 per vertex
    std::vector<float> normals;            // 3 per vertex, unit length
    std::vector<float> colors;             // 3 per vertex, or empty
    std::vector<float> texcoords;          // 2 per vertex, or empty
    std::vector<std::uint32_t> triangles;  // 3 per triangle
    std::vector<std::uint32_t> edges;      // 2 per edge
};

// Writes geometry as a Wavefront OBJ file, atomically.
VKMORPH_API void saveObj(const std::filesystem::path& path, const Geometry& geometry);
// Writes geometry as a glTF 2.0 file, atomically: binary (GLB) when the name ends in .glb, else JSON with the
// buffer inside (a data: URI).
VKMORPH_API void saveGltf(const std::filesystem::path& path, const Geometry& geometry);
// Bytes as a file, atomically (a temporary name beside it, then a rename): it is whole or not there.
VKMORPH_API void saveFile(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);
// A frame as a PNG file, atomically (a temporary name, then a rename); or as PNG bytes in memory.
VKMORPH_API void savePng(const std::filesystem::path& path, const RgbaImage& image);
VKMORPH_API std::vector<std::uint8_t> encodePng(const RgbaImage& image);

// --- The device ----------------------------------------------------------------------------------------------------

struct DeviceOptions {
    bool validation = false; // VK_LAYER_KHRONOS_validation with synchronization validation
    std::string device;      // index (as listDevices() numbers them) or part of a name; empty: the best device
    // Where compiled pipelines are kept between runs (one file per driver and device); empty: nowhere.
    std::filesystem::path pipelineCacheDirectory;
};

struct DeviceDescription {
    std::uint32_t index = 0;
    std::string name, type, driver; // type: "discrete", "integrated", "virtual", "cpu", "other"
    std::uint32_t apiVersion = 0;
    bool usable = false;
    std::string whyNotUsable;
};
// The Vulkan devices of this machine, usable or not.
VKMORPH_API std::vector<DeviceDescription> listDevices();

// The application's Vulkan objects. The device must be Vulkan 1.3 with the dynamicRendering, synchronization2,
// maintenance4 and (Vulkan 1.2) bufferDeviceAddress features enabled; `queue` must do graphics and compute. vkmorph
// never destroys them, and they must outlive the Engine.
struct ApplicationDevice {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    std::uint32_t queueFamily = 0;
    VkQueue queue = VK_NULL_HANDLE;
    std::filesystem::path pipelineCacheDirectory; // as in DeviceOptions
};

// The Vulkan device vkmorph renders with.
class VKMORPH_API Engine {
public:
    explicit Engine(const DeviceOptions& options = {}); // creates its own instance and device
    explicit Engine(const ApplicationDevice& device);   // uses the application's
    ~Engine();
    Engine(Engine&&) noexcept;
    Engine& operator=(Engine&&) noexcept;

    const DeviceDescription& device() const;
    std::string deviceName() const;
    // Validation messages (warnings and errors) so far; 0 without validation.
    std::uint32_t validationMessages() const;

    struct Impl;
    Impl& impl() const { return *impl_; }

private:
    std::unique_ptr<Impl> impl_;
};

// --- The morph ---------------------------------------------------------------------------------------------------

// A morph through keyframes A -> B -> C ..., built once on the CPU: alignment and, between meshes of different
// topology, the correspondence. One parameter t in 0..1 runs over all segments, segment after segment, eased
// within each (MorphSettings::easing); t = k / segments is keyframe k exactly.
class VKMORPH_API Morph {
public:
    // `progress`, when set, is told each stage of the build as it begins (segment, stage, share done).
    explicit Morph(std::vector<Mesh> keyframes, const MorphSettings& settings = {},
                   const MorphProgressFn& progress = {});
    // Blend shapes (the glTF model): a base and 1 to 7 targets of the same vertex count (their positions and
    // normals; the base's triangles, edges and points), rendered with Renderer::render(weights) as
    // p = base + sum_k weights[k] * (target_k - base); render(t) morphs from the base to the first target.
    static Morph blendShapes(Mesh base, std::vector<Mesh> targets);
    ~Morph();
    Morph(Morph&&) noexcept;
    Morph& operator=(Morph&&) noexcept;

    std::size_t segmentCount() const;
    std::size_t keyframeCount() const;
    const std::string& keyframeSource(std::size_t keyframe) const;
    // How segment i's correspondence was made.
    const CorrespondenceReport& report(std::size_t segment) const;
    // How close segment i's ends are to its keyframes (samples both surfaces densely: seconds on large meshes).
    Fidelity fidelity(std::size_t segment) const;
    // The shared mesh segment i morphs, at its start (t = 0) and at its end (t = 1): the correspondence as data.
    Geometry segmentStart(std::size_t segment) const;
    Geometry segmentEnd(std::size_t segment) const;
    // The morphed geometry at t as the device's morph pass computes it (in the aligned keyframes' space, before
    // any render transform): what a frame at t draws.
    Geometry geometry(Engine& engine, double t) const;

    struct Impl;
    const Impl& impl() const { return *impl_; }

private:
    friend class Renderer;
    explicit Morph(std::unique_ptr<Impl> impl);
    // The meshes' data, moved out of the handles that are its only owners, copied from the others.
    static std::vector<MeshData> takeData(std::vector<Mesh>& meshes);
    std::unique_ptr<Impl> impl_;
};

// What a glTF export of a morph wrote: each morph target, the keyframe it reaches and, for a carried one, how near
// its shape comes to that keyframe.
struct GltfTargetReport {
    std::string name;         // the target's name: its keyframe's file stem
    std::size_t keyframe = 0; // the keyframe it reaches
    // Located through the shared meshes of later segments, whose keyframes have other topologies than the first
    // segment's (see saveGltf); false where the target is a segment's own end.
    bool carried = false;
    // Carried targets only (0 otherwise): the symmetric Hausdorff distance between the target's shape and the
    // keyframe (aligned), as a fraction of the keyframe's bounding-box diagonal, measured as Morph::fidelity does.
    double fidelity = 0.0;
};
struct GltfMorphReport {
    std::vector<GltfTargetReport> targets;
};

// Writes the morph as one glTF 2.0 mesh with morph targets (GLB for .glb, else JSON with the buffer inside),
// atomically: the base is the first keyframe's shape, target k reaches keyframe k + 1 (positions and normals), and
// a looping morph whose last segment ends elsewhere than the base has one more target, the first keyframe again;
// so any correspondence becomes a plain blend-shape mesh. `times` (the t of each frame, e.g. sequenceTimes) played
// at `fps` become a LINEAR weights animation that reproduces the sequence, holds and easing included; none when
// empty. The mesh is the first segment's shared mesh. Where a later segment morphs another shared mesh (keyframes of
// other topologies), the mesh's vertices are carried through it: each is located on that segment's start shape
// (its closest point) and the target takes the same point of its end shape. Carried shapes lie on the keyframes'
// surfaces at the mesh's vertices, so they are as faithful as the first mesh is dense (the report says how
// faithful). An Input Error for a segment that cannot carry them (a volumetric one, one without triangles); a
// Usage Error for per-vertex timing (a sweep, a weight map), which glTF weights cannot express.
VKMORPH_API GltfMorphReport saveGltf(const std::filesystem::path& path, const Morph& morph,
                                     std::span<const double> times = {}, double fps = 30.0);

// Which segment t falls in and where in it (eased): the one mapping every frame uses.
struct MorphPosition {
    std::uint32_t segment = 0;
    float local = 0.0f; // eased, 0 = the segment's start keyframe, 1 = its end
};
VKMORPH_API MorphPosition locate(const Morph& morph, double t);

// The t of each frame of a sequence of `frames` frames that shows each keyframe for `hold` frames (at least one)
// and spreads the rest evenly over the segments. A Usage Error (setting "frames") when there are too few frames.
VKMORPH_API std::vector<double> sequenceTimes(const Morph& morph, std::uint32_t frames, std::uint32_t hold = 0);

// --- Frames --------------------------------------------------------------------------------------------------------

// An application's colour image to render into: R8G8B8A8_UNORM, of the renderer's size, in `layout` when the
// recorded commands run (UNDEFINED discards its contents). They leave it in VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
// last written by VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT with VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT:
// the application's next use of the image needs a barrier from there.
struct TargetImage {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
};

// One frame measured stage by stage on the device (each stage its own submission, timed by GPU timestamps).
struct FrameTimings {
    double morphMs = 0, cullMs = 0, rasterMs = 0, readbackMs = 0; // cull 0 without a cull pass
    // Surface triangles (between a volumetric morph's ends: those its pass made), and those the cull pass kept.
    std::uint32_t triangles = 0, trianglesKept = 0;
    bool culled = false;                            // the surface went through the cull pass
    double morphBytesPerVertex = 0;                 // what the morph pass reads and writes per vertex
};

// Renders frames of a morph. Everything a frame needs is created here, once.
class VKMORPH_API Renderer {
public:
    // Usage Errors name the setting (e.g. "edgeWidth") for values the meshes or the device cannot honour.
    Renderer(Engine& engine, const Morph& morph, const RenderSettings& settings = {});
    // Takes the morph's meshes over instead of copying them (the morph is left empty).
    Renderer(Engine& engine, Morph&& morph, const RenderSettings& settings = {});
    ~Renderer();
    Renderer(Renderer&&) noexcept;
    Renderer& operator=(Renderer&&) noexcept;

    // The frame at t in 0..1 over the whole morph (see Morph), in host memory; waits for the device. A t outside
    // 0..1, or NaN, is a Usage error (setting "t"); so is one in the times given to renderFrames.
    RgbaImage render(double t);
    void render(double t, RgbaImage& into); // reuses `into`'s storage
    // Blend shapes: one weight per target (see Morph::blendShapes), any values (not only 0..1).
    RgbaImage render(std::span<const float> weights);
    // Frames at times[0], times[1], ... through a pipeline (the device draws the next frames while `take` has the
    // last one); `take(i, frame)` gets them in order. When `take` throws, the frames in flight are dropped.
    void renderFrames(std::span<const double> times, const std::function<void(std::size_t, const RgbaImage&)>& take);
    // The frame at t, measured per stage (for benchmarks).
    FrameTimings renderMeasured(double t, RgbaImage& into);
    // How long each stage of setting the renderer up took (vertex-cache order, the morph pass's adjacency and
    // upload, the cull data, ...), in the order they ran.
    const std::vector<StageTime>& setupStages() const;
    // Records the morph and raster passes into the application's command buffer, drawing into its image (see
    // TargetImage). Submit it to the engine's queue; it must complete before the next frame is recorded.
    void record(VkCommandBuffer cmd, double t, const TargetImage& target);

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

// --- Benchmarks ----------------------------------------------------------------------------------------------------

// The reference the morph pass is measured against (`vkmorph bench`, row morph-ref): the least a morph of
// `vertices` vertices can do on the engine's device, two shapes of positions and normals read as texel buffers,
// o = mix(a, b, t), normals normalised, written to a storage buffer (96 bytes a vertex). Each measure() is timed as
// FrameTimings::morphMs is (GPU timestamps, a submission of its own), in milliseconds; a benchmark interleaves
// them with its frames so that both see the same machine.
class VKMORPH_API ReferenceMorph {
public:
    // Whether the count fits the device's texel and storage buffer ranges (the morph pass has no such limit).
    static bool fits(Engine& engine, std::size_t vertices);
    // A Usage Error where it does not fit.
    ReferenceMorph(Engine& engine, std::size_t vertices);
    ~ReferenceMorph();
    ReferenceMorph(ReferenceMorph&&) noexcept;
    ReferenceMorph& operator=(ReferenceMorph&&) noexcept;
    std::size_t vertices() const;
    double measure(float t);

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

// --- Outputs -------------------------------------------------------------------------------------------------------

// Writes frames 0 .. frameCount - 1 as the settings say: PNG files, a stream, an animated WebP or GIF, an mp4 or
// webm video (through the ffmpeg program), a contact sheet (see OutputSettings). Everything is checked in the constructor and nothing is
// written before the first frame; files are written atomically, so a run that fails leaves no half-made file.
class VKMORPH_API FrameWriter {
public:
    // A stream ("-") goes to `stream` (null: stdout), which the writer does not close.
    explicit FrameWriter(const OutputSettings& settings, std::FILE* stream = nullptr);
    ~FrameWriter();
    FrameWriter(FrameWriter&&) noexcept;
    FrameWriter& operator=(FrameWriter&&) noexcept;
    // Frame `index` (0..frameCount-1) of the sequence, of the settings' width and height (a Usage error
    // otherwise).
    void write(std::uint32_t index, const RgbaImage& frame);
    void finish(); // after the last frame: flushes a stream, writes the sheet
    std::string describe() const; // what was written, e.g. "out/frame_0000.png .. frame_0029.png"
    // Whether each frame is a file of its own (PNG frames), so that a run may write only some of them; a stream,
    // an animation, a video or a contact sheet takes every frame, in order.
    bool framesStandAlone() const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

// Files beside the frames that match the output's numbered pattern with a number of frameCount or more: left by an
// earlier, longer run, a tool that reads the pattern (ffmpeg -i frame_%04d.png) would take them for frames of this
// one. None for a stream or a single file. Throws as FrameWriter does for an output that is not valid.
VKMORPH_API std::vector<std::filesystem::path> staleFrames(const OutputSettings& settings);

} // namespace vkmorph
