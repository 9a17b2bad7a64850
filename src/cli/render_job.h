// A render job: every option of `vkmorph render`, as the user gives them, on the command line or in a JSON job
// file (`--job job.json`; flags given on the command line override the file). `--print-job` writes the effective
// job back as JSON, so any run can be repeated exactly.
//
// JSON keys are the long option names without the dashes, with the same values: strings, numbers, booleans, and
// lists for options that take several values, e.g. {"frames": 60, "mode": "surface+wire", "rotate": [0, 30, 0]}.
// Unknown keys and values of the wrong type are errors that name the file and the key.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vkmorph/vkmorph.hpp"

namespace CLI { class App; }

namespace vkmorph::cli {

// The most frames one render takes, on the command line and in a job file alike.
constexpr std::uint32_t kMaxFrames = 1000000;

struct RenderJob {
    std::vector<std::string> meshes;     // keyframes A B [C ...], or none for the built-in demo
    std::uint32_t frames = 30;           // in total, keyframes and holds included
    bool framesGiven = false;            // `frames` set on the command line or in the job file, not the default
    bool loop = false;                   // a last segment back to the first keyframe
    std::uint32_t hold = 0;              // frames each keyframe is shown (at least one)
    std::string easing = "linear";
    std::string align = "bounds";
    std::string correspondence = "auto";
    std::string grid = "auto";           // the volume correspondence's samples along the longest axis, or auto
    std::string normals = "auto";
    std::string sweep = "none";
    float sweepSoftness = 0.3f;
    std::string weightMap;
    std::optional<double> t;             // render one frame at this t instead of a sequence
    std::string animation;               // glTF: the weights animation to play (index or name); empty: the first
    std::vector<float> weights;          // glTF: one frame of these morph-target weights
    std::string shard;                   // "I/N": only frames I, I + N, I + 2N, ...
    std::string framesRange;             // "A:B": only frames A .. B - 1
    std::string size = "512x512";
    std::string out = "vkmorph-frames";
    std::string format = "auto";
    std::string sheet;
    std::uint32_t sheetColumns = 0;
    double fps = 30.0;
    std::optional<double> quality;       // lossy WebP at this quality (0..100); none: lossless
    bool dither = false;                 // GIF: ordered dithering
    std::string report;                  // a report folder (index.html, the animation, the sheet, the job)

    std::string mode = "surface";
    std::string shading = "gouraud";
    std::string color = "#d99e5c";
    bool vertexColors = true;
    float edgeWidth = 1.0f;
    std::string edgeStyle = "solid";
    std::string edgeColor = "auto";
    std::string vertexShape = "circle";
    float vertexSize = 5.0f;
    std::string vertexColor = "#f25933";
    std::uint32_t msaa = 1;
    std::string background = "#1f2129";
    std::string raster = "auto";       // what rasterises edges and markers: auto, graphics or compute

    std::vector<float> translate{0.0f, 0.0f, 0.0f}; // the whole scene
    std::vector<float> rotate{0.0f, 0.0f, 0.0f};
    std::vector<float> scale{1.0f, 1.0f, 1.0f};
    std::vector<std::string> modelTranslate;         // "INDEX:x,y,z", per mesh
    std::vector<std::string> modelRotate;
    std::vector<std::string> modelScale;

    std::string projection = "ortho";
    std::vector<float> camera;                       // eye position; empty: fitted from `view`
    std::vector<float> view{30.0f, 20.0f};           // yaw, pitch in degrees
    float fov = 40.0f;
    float orbit = 0.0f;
    std::vector<float> light;                        // offset from the centre in bounding radii; empty: default
    std::string lightColor = "#ffffff";
    float lightIntensity = 0.8f;
    float ambient = 0.2f;

    bool clean = false;                  // remove the frames of an earlier, longer run first
    std::string device;
    bool validate = false;
    bool quiet = false;
};

// Adds every job option to the `render` subcommand, bound to `job`, plus --job and --print-job.
class RenderJobOptions {
public:
    RenderJobOptions(CLI::App& command, RenderJob& job);
    ~RenderJobOptions();

    // After parsing: merges the --job file under the options given on the command line (they win).
    void applyJobFile();
    bool printJobRequested() const;

private:
    struct Fields;
    RenderJob& job_;
    std::string jobFile_;
    bool printJob_ = false;
    Fields* fields_;
};

// The job as JSON (pretty-printed, keys in a fixed order): the format --job reads.
std::string toJson(const RenderJob& job);
// Reads a job file; `name` is used in messages. Throws an Input Error for bad JSON, values nested deeper than a job's,
// unknown keys, wrong types or a NUL in a string. `line` > 0: the text is that line of the file (a batch job).
RenderJob jobFromJson(const std::string& text, const std::string& name, std::size_t line = 0);

// Makes the job's relative paths (meshes, weight map, output, sheet) relative to the job file's directory, as they
// are written in it. Nothing for stdin ("-").
void placeBeside(RenderJob& job, const std::string& jobFile);

// The frames the job renders: one for a single mesh that does not orbit (a still) unless `frames` was given,
// else `frames`.
std::uint32_t framesToRender(const RenderJob& job);

// Mesh files loaded two at a time, in their order; where any fails, the Error of the first in the list that
// fails, as loading them one after another would give (nothing after it is started once it is known).
std::vector<Mesh> loadMeshFiles(const std::vector<std::string>& paths);

// The job's meshes: its files, or the built-in demo's two shapes when it names none. Warnings (a missing material
// file) go to `warnings`.
std::vector<Mesh> loadKeyframes(const RenderJob& job, std::vector<std::string>* warnings = nullptr);

// The morph settings the job asks for (the weight map read from its file). Usage Errors name the option.
MorphSettings toMorphSettings(const RenderJob& job);

// Loads the job's meshes and builds the morph. Throws a Usage or Input Error before any device work.
// `infos`, when given, receives each keyframe's MeshInfo.
Morph prepareMorph(const RenderJob& job, std::vector<std::string>* warnings = nullptr,
                   std::vector<MeshInfo>* infos = nullptr);

// The render settings the job asks for, with the raster switches of the environment (see environment.h). Throws a
// Usage Error naming the option for values that are not valid.
RenderSettings toRenderSettings(const RenderJob& job);

// Reads a weight map: one number in 0..1 per vertex, separated by white space; `#` starts a comment. At most 16 MiB
// a line and 64 MiB in all.
std::vector<float> readWeightMap(const std::string& path);
// The same from text in memory; `name` is used in messages.
std::vector<float> weightMapFromText(const std::string& text, const std::string& name);

} // namespace vkmorph::cli
