// The typed settings of a morph and of its frames: plain values that every layer shares and the public API
// exposes as they are (src/vkmorph/vkmorph.hpp includes this header; the installed header carries it inline).
// Standard headers only. Invalid values are found where they are used and reported as a vkmorph::Error whose
// setting() names the field (e.g. "edgeWidth").
#pragma once
#ifndef VKMORPH_CORE_SETTINGS_H
#define VKMORPH_CORE_SETTINGS_H

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vkmorph {

struct Vec3 {
    float x = 0.0f, y = 0.0f, z = 0.0f;
    friend bool operator==(const Vec3&, const Vec3&) = default;
};

// Linear 0..1 components; alpha 1 is opaque.
struct Color {
    float r = 0.0f, g = 0.0f, b = 0.0f, a = 1.0f;
    friend bool operator==(const Color&, const Color&) = default;
};

// An axis-aligned box.
struct Box {
    Vec3 min, max;
};

// Translate, rotate and scale: scale, then rotate (about x, then y, then z), both about a pivot, then translate.
struct Transform {
    Vec3 translate{0.0f, 0.0f, 0.0f};
    Vec3 rotateDegrees{0.0f, 0.0f, 0.0f};
    Vec3 scale{1.0f, 1.0f, 1.0f};
};

// --- The morph ---------------------------------------------------------------------------------------------------

// Putting the keyframes in a common frame before a morph.
enum class Alignment {
    None,   // as given
    Center, // bounding-box centres moved to the origin
    Bounds, // centred, and each later keyframe scaled uniformly to the first one's bounding-box diagonal (default)
    // Rigid, for the volumetric morph's blend: each later keyframe moved, turned and scaled uniformly to the first
    // one's surface centroid, principal axes and spread, the turn the axis permutation and signs (or none) under
    // which the two insides overlap most.
    Principal,
};

// How two keyframes of different topology are made into one mesh in two shapes.
enum class CorrespondenceMethod {
    Auto,    // VertexByVertex when the two have the same vertices and triangles, else Sphere, else Volume
    VertexByVertex, // the same vertices and triangles in two shapes (an Input Error for meshes that are not)
    Index,   // the original program's mode: vertex i of A goes to vertex i % nB of B
    Project, // one-sided: A's triangles, refined, with A's vertices going to their closest points on B
    TwoWay,  // A's and B's triangles together, each projected onto the other mesh at its other end
    Sphere,  // one surface through a common spherical parameterisation (genus 0): one mesh's triangles, refined
    Volume,  // signed distance fields of both, blended and made into a surface per frame; the ends draw the inputs
};

// Which normals a frame is shaded with.
enum class NormalMode {
    Auto,      // recomputed where the segment is one mesh in two shapes whose normals come from its triangles
    Recompute, // from the morphed geometry, on the device, every frame
    Lerp,      // the ends' normals blended and normalised
};

// The morph travels across the model along an axis (each vertex starts when the front reaches it).
enum class SweepAxis { None, X, Y, Z, NegX, NegY, NegZ };

// How the morph parameter moves between two keyframes; every curve maps 0 to 0 and 1 to 1 exactly.
enum class Easing { Linear, Smoothstep, QuadInOut, CubicInOut, SineInOut };

struct MorphSettings {
    Alignment align = Alignment::Bounds;
    CorrespondenceMethod correspondence = CorrespondenceMethod::Auto;
    // The volumetric morph's grid: samples along the longest axis of the pair's bounds, 16..512 (memory, build
    // time and each frame's work grow as its cube), or 0: automatic, 128 unless the fields' surface there misses
    // 0.5 % of the diagonal of a closed keyframe, then 192 or 256 (CorrespondenceReport::volumeGridReason says why).
    std::uint32_t grid = 0;
    NormalMode normals = NormalMode::Auto;
    SweepAxis sweep = SweepAxis::None;
    float sweepSoftness = 0.3f;    // width of the sweep's front, a fraction of the morph, in (0, 10]
    // When each vertex morphs: one value in 0..1 per vertex of every segment's shared mesh (0 first, 1 last);
    // empty: every vertex at once. Not together with a sweep.
    std::vector<float> weightMap;
    Easing easing = Easing::Linear; // within each segment
    bool loop = false;              // a last segment from the last keyframe back to the first
};

// --- The frames --------------------------------------------------------------------------------------------------

// What is drawn. Any combination; hiddenLine draws the surface into the depth buffer only, so edges behind it are
// hidden and only the visible edges show.
struct RenderModes {
    bool surface = true;
    bool wire = false;
    bool points = false;
    bool hiddenLine = false;
};

enum class Shading { Gouraud, Flat, Phong };
enum class EdgeStyle { Solid, Dotted };
enum class VertexShape { None, Circle, Square };
enum class Projection { Orthographic, Perspective };

struct ViewAngles {
    float yawDegrees = 30.0f;   // turn about the vertical (y) axis; 0 looks along -z
    float pitchDegrees = 20.0f; // look down from above
};

struct CameraSettings {
    Projection projection = Projection::Orthographic;
    std::optional<Vec3> eye;    // world position looking at the centre of the bounds; default from `view`
    ViewAngles view;
    float fovDegrees = 40.0f;   // perspective: the field of view across the smaller side of the frame, in (0, 180)
    // A turntable: the camera turns this far about the vertical axis over the sequence (0 at t = 0, all at t = 1).
    float orbitDegrees = 0.0f;
};

struct LightSettings {
    // Offset of the point light from the centre of the bounds, in units of the bounding-sphere radius, world axes.
    // Default: above, left of and in front of the camera (it follows the camera when it orbits).
    std::optional<Vec3> position;
    Color color{1.0f, 1.0f, 1.0f, 1.0f};
    float intensity = 0.8f; // diffuse, >= 0
    float ambient = 0.2f;   // >= 0
};

// A choice the renderer makes by itself unless told.
enum class Switch { Auto, Off, On };

// What rasterises the edges, the vertex markers and the surface's small triangles.
enum class RasterPath {
    Auto,     // by the device and the primitives per pixel (docs/performance.md)
    Graphics, // the graphics pipeline
    // Compute shaders, for what they draw pixel for pixel as the graphics pipeline does: 1-pixel solid edges and
    // markers up to 16 pixels, single-sampled, on a device that can sample its depth format; the surface's
    // triangles of a few pixels (Gouraud or hidden-line, single-sampled, 64-bit buffer atomics); the graphics
    // pipeline for the rest.
    Compute,
};

// How the device does the work. Every choice draws the same picture; these are for measurements and tests.
struct RasterSettings {
    RasterPath path = RasterPath::Auto;
    // The compute pass that drops surface triangles which cannot cover a pixel centre before the draw. Auto: on
    // above 2 triangles per pixel where the device can run it.
    Switch computeCull = Switch::Auto;
    // Triangles the cull pass's compacted list holds; 0: the default (all up to a million, an eighth beyond).
    // Frames that keep more fall back to drawing every triangle.
    std::uint32_t cullCapacity = 0;
    bool backFaceCulling = true;  // closed surfaces: back faces are not rasterised
    bool lineEdges = true;        // 1-pixel solid edges as Vulkan lines (false: as quads, like wider edges)
    bool vertexCacheOrder = true; // surface triangles reordered for the vertex cache (up to 4M triangles)
};

struct RenderSettings {
    std::uint32_t width = 512;
    std::uint32_t height = 512;
    std::uint32_t samples = 1; // MSAA samples per pixel (1, 2, 4, 8 as the device allows), resolved before readback

    RenderModes modes;
    Shading shading = Shading::Gouraud;
    Color baseColor{217 / 255.0f, 158 / 255.0f, 92 / 255.0f, 1.0f}; // #d99e5c
    bool vertexColors = true; // use the mesh's per-vertex colours when it has them

    float edgeWidth = 1.0f;   // pixels, in (0, 64]
    EdgeStyle edgeStyle = EdgeStyle::Solid;
    std::optional<Color> edgeColor; // default: dark over a surface, light over the background

    VertexShape vertexShape = VertexShape::Circle;
    float vertexSize = 5.0f;  // pixels across, in (0, 256]
    Color vertexColor{242 / 255.0f, 89 / 255.0f, 51 / 255.0f, 1.0f}; // #f25933

    Color background{31 / 255.0f, 33 / 255.0f, 41 / 255.0f, 1.0f}; // #1f2129; alpha 0 for a transparent background

    Transform scene;                 // applied to the whole morph, about the centre of its bounds
    std::vector<Transform> models;   // keyframe k's transform (k = 0 the start), each about its own centre
    CameraSettings camera;
    LightSettings light;
    // The bounds the camera is fitted to; default: those of every frame of the morph. Set it to frame different
    // morphs (or parts of one) identically.
    std::optional<Box> fitBounds;

    RasterSettings raster;
};

// --- Outputs -------------------------------------------------------------------------------------------------------

// Where the frames of a run go: numbered PNG files, a single PNG, a Y4M or raw RGBA stream, a contact sheet, or a
// sheet beside one of the others.
struct OutputSettings {
    // "DIR/", an existing directory, or "DIR" with neither a '%' nor a .png ending: DIR/frame_0000.png, ...
    // (a video or image name such as "morph.mp4" is refused with a hint instead of becoming a directory).
    // "out/f_%04d.png": a pattern (%d, %0Nd; %% for a percent sign). "frame.png": one file, for one frame.
    // "-": a stream. Empty: no frames, only the contact sheet.
    // "morph.webp", "morph.gif": one animated image; "morph.mp4", "morph.webm": a video made by the ffmpeg program
    // (see `ffmpeg`). ".apng" is refused: no library of Debian 12 writes animated PNG (docs/design.md).
    std::string out;
    // "auto" (from the name: png for files, webp, gif, mp4 or webm by the extension, y4m for "-"), "png", "y4m" or
    // "rgba" (the last two for "-" only), or "webp", "gif", "mp4", "webm", which must match the extension.
    std::string format = "auto";
    // A contact sheet PNG of frames across the morph, written at the end; empty: none.
    std::string sheet;
    // Tile columns of the sheet; 0: about the square root of the tile count.
    std::uint32_t sheetColumns = 0;
    std::uint32_t frameCount = 0; // at least 1
    std::uint32_t width = 0;      // of every frame, at least 1
    std::uint32_t height = 0;
    // Frames per second of a Y4M stream, an animation or a video (> 0, at most 1000); 29.97 is written as
    // 30000:1001 in Y4M. A GIF counts in hundredths of a second: its delays alternate so that they add up.
    double fps = 30;
    // How often an animation (WebP, GIF) plays: 0 for ever, 1 once, N times. Videos carry no loop count.
    std::uint32_t loopCount = 0;
    // Animated WebP: nullopt is lossless (the frames exactly); 0..100 is lossy at that quality (75 is libwebp's
    // default). Only for WebP.
    std::optional<float> quality;
    // GIF: an ordered (Bayer 8x8) dither of each frame to its palette; off, each pixel takes the nearest colour.
    bool dither = false;
    // The program that makes mp4 and webm files, found on PATH as a shell finds it (or a path to it).
    std::string ffmpeg = "ffmpeg";
    // Threads that encode PNG frames while the next ones are drawn (0: on the calling thread). One by default:
    // lavapipe's own threads want the other cores (docs/performance.md).
    std::uint32_t encoderThreads = 1;
};

} // namespace vkmorph

#endif // VKMORPH_CORE_SETTINGS_H
