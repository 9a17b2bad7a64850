#include "cli/render_job.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/environment.h"
#include "cli/option_values.h"
#include "cli/text_input.h"

namespace vkmorph::cli {
namespace {

using json = nlohmann::ordered_json;

// One option: how it appears on the command line, how it is read from and written to JSON, how it is copied.
struct Field {
    std::string key;   // the JSON key and the long option name
    std::function<CLI::Option*(CLI::App&, RenderJob&)> addOption;
    std::function<void(const json&, RenderJob&, const std::string& file)> read;
    std::function<json(const RenderJob&)> write;
    std::function<void(const RenderJob& from, RenderJob& to)> copy;
};

// Text in a message, cut short when long.
std::string cutShort(std::string text) {
    constexpr std::size_t kShown = 60;
    if (text.size() > kShown) text = text.substr(0, kShown - 3) + "...";
    return text;
}

// A value as the message shows it: its JSON, cut short.
std::string shown(const json& value) { return cutShort(value.dump()); }

[[noreturn]] void wrongType(const std::string& file, const std::string& key, const json& value, const char* expected) {
    throw Error(ErrorKind::Input, file + ": '" + key + "' must be " + expected + ", not " + shown(value));
}

// Every string of a job is a name, a path or a value of an option: none holds a NUL, which would cut it short
// where the system reads it ("a.obj\u0000junk" would load a.obj).
std::string stringValue(const json& v, const std::string& file, const std::string& key) {
    std::string text = v.get<std::string>();
    if (text.find('\0') != std::string::npos)
        throw Error(ErrorKind::Input, file + ": '" + key + "' holds a NUL character (\\u0000), which no name or path "
                                      "may: " + shown(v));
    return text;
}

void readValue(const json& v, std::string& out, const std::string& file, const std::string& key) {
    if (!v.is_string()) wrongType(file, key, v, "a string");
    out = stringValue(v, file, key);
}
void readValue(const json& v, std::uint32_t& out, const std::string& file, const std::string& key) {
    // A key with a range of its own has it here as on the command line; the others take any uint32.
    const bool frames = key == "frames";
    const std::int64_t low = frames ? 1 : 0;
    const std::int64_t high = frames ? kMaxFrames : std::numeric_limits<std::uint32_t>::max();
    if (!v.is_number_integer() || (v.is_number_unsigned() && v.get<std::uint64_t>() > std::uint64_t(high)) ||
        v.get<std::int64_t>() < low || v.get<std::int64_t>() > high)
        wrongType(file, key, v, ("a whole number from " + std::to_string(low) + " to " + std::to_string(high)).c_str());
    out = v.get<std::uint32_t>();
}
// A number that a float holds (1e39 would become infinity, and print back as null).
bool isFloat(const json& v) {
    return v.is_number() && std::isfinite(v.get<double>()) &&
           std::abs(v.get<double>()) <= double(std::numeric_limits<float>::max());
}

void readValue(const json& v, float& out, const std::string& file, const std::string& key) {
    if (!isFloat(v)) wrongType(file, key, v, "a number");
    out = v.get<float>();
}
void readValue(const json& v, bool& out, const std::string& file, const std::string& key) {
    if (!v.is_boolean()) wrongType(file, key, v, "true or false");
    out = v.get<bool>();
}
void readValue(const json& v, std::vector<std::string>& out, const std::string& file, const std::string& key) {
    if (!v.is_array()) wrongType(file, key, v, "a list of strings");
    out.clear();
    for (const json& item : v) {
        if (!item.is_string()) wrongType(file, key, v, "a list of strings");
        out.push_back(stringValue(item, file, key));
    }
}
void readValue(const json& v, std::vector<float>& out, const std::string& file, const std::string& key) {
    if (!v.is_array()) wrongType(file, key, v, "a list of numbers");
    out.clear();
    for (const json& item : v) {
        if (!isFloat(item)) wrongType(file, key, v, "a list of numbers");
        out.push_back(item.get<float>());
    }
}
void readValue(const json& v, double& out, const std::string& file, const std::string& key) {
    if (!v.is_number() || !std::isfinite(v.get<double>())) wrongType(file, key, v, "a number");
    out = v.get<double>();
}
void readValue(const json& v, std::optional<double>& out, const std::string& file, const std::string& key) {
    if (v.is_null()) {
        out.reset();
        return;
    }
    if (!v.is_number() || !std::isfinite(v.get<double>())) wrongType(file, key, v, "a number or null");
    out = v.get<double>();
}

json writeValue(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
// A float as written: the shortest decimal that reads back as the same float (0.3, not 0.30000001192092896).
json writeValue(float v) {
    char text[32];
    const auto [end, ec] = std::to_chars(text, text + sizeof text, v);
    return ec == std::errc() ? json(std::strtod(std::string(text, end).c_str(), nullptr)) : json(double(v));
}
json writeValue(const std::vector<float>& v) {
    json list = json::array();
    for (float x : v) list.push_back(writeValue(x));
    return list;
}
template <class T> json writeValue(const T& v) { return json(v); }

template <class T>
Field field(std::string key, T RenderJob::*member, std::function<CLI::Option*(CLI::App&, T&)> add) {
    return Field{
        .key = key,
        .addOption = [add, member](CLI::App& app, RenderJob& job) { return add(app, job.*member); },
        .read = [key, member](const json& v, RenderJob& job, const std::string& file) {
            readValue(v, job.*member, file, key);
        },
        .write = [member](const RenderJob& job) { return writeValue(job.*member); },
        .copy = [member](const RenderJob& from, RenderJob& to) { to.*member = from.*member; },
    };
}

// The common case: an option taking one value (or a list, for vectors), with its default shown in --help.
template <class T> Field option(std::string key, std::string names, T RenderJob::*member, std::string help) {
    return field<T>(key, member, [names, help](CLI::App& app, T& value) {
        return app.add_option(names, value, help)->capture_default_str();
    });
}

Field listOption(std::string key, std::string names, std::vector<float> RenderJob::*member, std::size_t count,
                 std::string help) {
    return field<std::vector<float>>(key, member, [names, count, help](CLI::App& app, std::vector<float>& value) {
        // One argument "x,y,z": the mesh paths after it are not taken as more values.
        return app.add_option(names, value, help)->delimiter(',')->expected(int(count))->allow_extra_args(false)
            ->capture_default_str();
    });
}

// A repeatable option of one value each time: the mesh paths after it are not taken as more values.
Field repeatable(std::string key, std::string names, std::vector<std::string> RenderJob::*member, std::string help) {
    return field<std::vector<std::string>>(key, member, [names, help](CLI::App& app, std::vector<std::string>& value) {
        return app.add_option(names, value, help)->allow_extra_args(false);
    });
}

Field flag(std::string key, std::string names, bool RenderJob::*member, std::string help) {
    return field<bool>(key, member, [names, help](CLI::App& app, bool& value) {
        return app.add_flag(names, value, help);
    });
}

// --grid: "auto" or a number. A job file holds either, a number as a number, checked where it is read.
Field gridOption() {
    Field grid = option("grid", "--grid", &RenderJob::grid, kGridHelp);
    grid.read = [](const json& v, RenderJob& job, const std::string& file) {
        std::string text = v.is_string() ? stringValue(v, file, "grid")
                           : v.is_number_unsigned() && v.get<std::uint64_t>() <= 512 ? std::to_string(v.get<std::uint64_t>())
                                                                                       : "";
        if (!gridValue(text)) wrongType(file, "grid", v, kGridExpected);
        job.grid = std::move(text);
    };
    grid.write = [](const RenderJob& job) {
        const std::optional<std::uint32_t> samples = gridValue(job.grid);
        return samples && *samples != 0 ? json(*samples) : json(job.grid);
    };
    return grid;
}

std::vector<Field> makeFields() {
    std::vector<Field> f;
    f.push_back(field<std::vector<std::string>>("meshes", &RenderJob::meshes, [](CLI::App& app, auto& value) {
        return app.add_option("meshes", value, "Keyframes A.obj B.obj [C.obj ...] (one: that mesh, still or with --orbit; none: the built-in demo "
                              "morph)")
            ->expected(0, 64);
    }));
    f.push_back(option("frames", "--frames,-n", &RenderJob::frames,
                       "Frames in total; with two meshes and no hold, frame i is at t = i/(N-1); one mesh without --orbit: 1"));
    f.push_back(flag("loop", "--loop", &RenderJob::loop, "Morph back from the last keyframe to the first"));
    f.push_back(option("hold", "--hold", &RenderJob::hold,
                       "Frames each keyframe is held (0: shown in one frame, as if 1)"));
    f.push_back(option("easing", "--easing", &RenderJob::easing,
                       "linear, smoothstep, quad-in-out, cubic-in-out or sine-in-out, within each segment"));
    f.push_back(option("align", "--align", &RenderJob::align,
                       "none, center, bounds (centre all, scale each to the first mesh's bounding box), or principal "
                       "(centroids, principal axes and spread, turned for the most overlap)"));
    f.push_back(option("correspondence", "--correspondence", &RenderJob::correspondence,
                       "auto (vertex by vertex for the same topology, else sphere for two closed genus-0 meshes, "
                       "else volume), vertex, sphere, volume, two-way, project, or index "
                       "(the original program's pad/truncate)"));
    f.push_back(gridOption());
    f.push_back(option("normals", "--normals", &RenderJob::normals,
                       "auto, recompute (from the morphed geometry, on the GPU, each frame) or lerp; auto recomputes "
                       "unless a mesh brings its own normals"));
    f.push_back(option("sweep", "--sweep", &RenderJob::sweep,
                       "none, x, y, z, -x, -y or -z: the morph travels across the model along that axis"));
    f.push_back(option("sweep-softness", "--sweep-softness", &RenderJob::sweepSoftness,
                       "Width of the sweep's front, as a fraction of the whole morph"));
    f.push_back(option("weight-map", "--weight-map", &RenderJob::weightMap,
                       "Text file of one value in 0..1 per vertex: when each vertex morphs (0 first, 1 last)"));
    f.push_back(field<std::optional<double>>("t", &RenderJob::t, [](CLI::App& app, std::optional<double>& value) {
        return app.add_option_function<double>("--t", [&value](const double& t) { value = t; },
                                               "Render the single frame at this t (0..1) instead of a sequence");
    }));
    f.push_back(option("animation", "--animation", &RenderJob::animation,
                       "glTF with morph targets: play this animation of its weights (index or name; default: the "
                       "first that moves them), over its duration at --fps"));
    f.push_back(field<std::vector<float>>("weights", &RenderJob::weights, [](CLI::App& app, std::vector<float>& value) {
        return app.add_option("--weights", value,
                              "glTF with morph targets: render the single frame of these weights, one per target "
                              "(e.g. 0.3,0.7)")
            ->delimiter(',')
            ->allow_extra_args(false);
    }));
    f.push_back(option("shard", "--shard", &RenderJob::shard,
                       "I/N: render only frames I, I+N, I+2N, ... (0 <= I < N), to split a render across processes"));
    f.push_back(option("frames-range", "--frames-range", &RenderJob::framesRange,
                       "A:B: render only frames A to B-1 of the sequence"));
    f.push_back(option("size", "--size,-s", &RenderJob::size, "Frame size WIDTHxHEIGHT"));
    f.push_back(option("out", "--out,-o", &RenderJob::out,
                       "DIR/ (DIR/frame_0000.png ...), a pattern such as out/f_%04d.png, FILE.png for a single frame, "
                       "FILE.y4m for a Y4M video file, morph.webp or morph.gif (animated; --loop loops it), "
                       "morph.mp4 or morph.webm (by ffmpeg), - for a Y4M stream on stdout (vkmorph render -o - | "
                       "ffmpeg -i - -pix_fmt yuv420p morph.mp4: a video every player plays, at even sizes), or \"\" "
                       "with --sheet for the sheet alone"));
    f.push_back(flag("clean", "--clean", &RenderJob::clean,
                     "Remove the files an earlier, longer run left that match the output's pattern beyond the last "
                     "frame"));
    f.push_back(option("format", "--format", &RenderJob::format,
                       "auto (from --out's name), png, y4m or rgba: y4m and raw rgba are for --out -"));
    f.push_back(option("sheet", "--sheet", &RenderJob::sheet, "Also write a contact sheet of the morph to this PNG"));
    f.push_back(option("sheet-columns", "--sheet-columns", &RenderJob::sheetColumns,
                       "Columns of the contact sheet (0: automatic)"));
    f.push_back(option("fps", "--fps", &RenderJob::fps, "Frames per second of a Y4M stream, an animation or a video"));
    f.push_back(field<std::optional<double>>("quality", &RenderJob::quality, [](CLI::App& app, std::optional<double>& value) {
        return app.add_option_function<double>("--quality", [&value](const double& q) { value = q; },
                                               "Lossy WebP at this quality, 0..100 (default: lossless)");
    }));
    f.push_back(flag("dither", "--dither", &RenderJob::dither, "GIF: ordered dithering of each frame to its palette"));
    f.push_back(option("report", "--report", &RenderJob::report,
                       "Also write a report folder: index.html with the animation, the contact sheet, the job, the "
                       "meshes, the correspondence and timings"));
    f.push_back(option("mode", "--mode,-m", &RenderJob::mode,
                       "surface, wire, points, hidden-line, or a combination joined by + (surface+wire, wire+points)"));
    f.push_back(option("shading", "--shading", &RenderJob::shading, "gouraud, flat or phong"));
    f.push_back(option("color", "--color", &RenderJob::color, "Surface colour (#rrggbb or r,g,b in 0..1)"));
    f.push_back(flag("vertex-colors", "--vertex-colors,!--no-vertex-colors", &RenderJob::vertexColors,
                     "Use the mesh's per-vertex colours when it has them (default: on)"));
    f.push_back(option("edge-width", "--edge-width", &RenderJob::edgeWidth, "Edge width in pixels"));
    f.push_back(option("edge-style", "--edge-style", &RenderJob::edgeStyle, "solid or dotted"));
    f.push_back(option("edge-color", "--edge-color", &RenderJob::edgeColor,
                       "Edge colour, or auto (dark over a surface, light over the background)"));
    f.push_back(option("vertex-shape", "--vertex-shape", &RenderJob::vertexShape, "none, circle or square"));
    f.push_back(option("vertex-size", "--vertex-size", &RenderJob::vertexSize, "Vertex marker size in pixels"));
    f.push_back(option("vertex-color", "--vertex-color", &RenderJob::vertexColor, "Vertex marker colour"));
    f.push_back(option("raster", "--raster", &RenderJob::raster,
                       "auto, graphics or compute: what rasterises edges, vertex markers and the surface's small "
                       "triangles (compute: 1-pixel solid edges, markers up to 16 px and triangles of a few pixels "
                       "in compute shaders; auto: by device and density)"));
    f.push_back(option("msaa", "--msaa", &RenderJob::msaa, "Samples per pixel, a count the device has (lavapipe: 1 or 4; another names those it has)"));
    f.push_back(option("background", "--background", &RenderJob::background,
                       "Background colour: #rrggbb, #rrggbbaa, r,g,b[,a], or transparent"));
    f.push_back(listOption("translate", "--translate", &RenderJob::translate, 3, "Move the whole scene by x,y,z"));
    f.push_back(listOption("rotate", "--rotate", &RenderJob::rotate, 3,
                           "Rotate the whole scene by x,y,z degrees about the centre of its bounds"));
    f.push_back(listOption("scale", "--scale", &RenderJob::scale, 3, "Scale the whole scene by x,y,z about its centre"));
    f.push_back(repeatable("model-translate", "--model-translate", &RenderJob::modelTranslate,
                       "INDEX:x,y,z moves one mesh (0 = start, 1 = end); repeatable"));
    f.push_back(repeatable("model-rotate", "--model-rotate", &RenderJob::modelRotate,
                       "INDEX:x,y,z rotates one mesh about its own centre, in degrees; repeatable"));
    f.push_back(repeatable("model-scale", "--model-scale", &RenderJob::modelScale,
                       "INDEX:x,y,z scales one mesh about its own centre; repeatable"));
    f.push_back(option("projection", "--projection", &RenderJob::projection, "ortho (fitted to the bounds) or perspective"));
    f.push_back(listOption("camera", "--camera", &RenderJob::camera, 3,
                           "Camera position x,y,z, looking at the centre of the bounds (default: fitted from --view)"));
    f.push_back(listOption("view", "--view", &RenderJob::view, 2, "Camera direction yaw,pitch in degrees"));
    f.push_back(option("fov", "--fov", &RenderJob::fov, "Perspective field of view in degrees"));
    f.push_back(option("orbit", "--orbit", &RenderJob::orbit,
                       "Turn the camera this many degrees about the vertical axis over the sequence"));
    f.push_back(listOption("light", "--light", &RenderJob::light, 3,
                           "Point light at centre + x,y,z bounding radii (default: above left of the camera)"));
    f.push_back(option("light-color", "--light-color", &RenderJob::lightColor, "Light colour"));
    f.push_back(option("light-intensity", "--light-intensity", &RenderJob::lightIntensity, "Diffuse intensity"));
    f.push_back(option("ambient", "--ambient", &RenderJob::ambient, "Ambient intensity"));
    f.push_back(option("device", "--device", &RenderJob::device,
                       "Vulkan device: index or part of its name (default: $VKMORPH_DEVICE, else the best one)"));
    f.push_back(flag("validate", "--validate", &RenderJob::validate,
                     "Enable VK_LAYER_KHRONOS_validation (also VKMORPH_VALIDATE=1); any message fails the run"));
    f.push_back(flag("quiet", "--quiet,-q", &RenderJob::quiet, "Print nothing but errors"));
    return f;
}

const std::vector<Field>& fields() {
    static const std::vector<Field> all = makeFields();
    return all;
}

constexpr std::size_t kMaxJobBytes = std::size_t{16} << 20; // a job of options is small
// 16 MiB a line, as an OBJ line; 64 MiB in all, 16 M values of "0.5\n".
constexpr TextLimits kWeightMapLimits{.maxLine = std::size_t{16} << 20, .maxTotal = std::size_t{64} << 20};
// A job's values are at most a list inside the object; anything deeper is not a job, and would only cost stack.
constexpr std::size_t kMaxJobDepth = 32;

// The byte offset of the first bracket that opens a value nested deeper than kMaxJobDepth, or npos. Strings are
// skipped (with their escapes); the text need not be valid JSON, the parser says what else is wrong.
std::size_t tooDeep(const std::string& text) {
    std::size_t depth = 0;
    bool inString = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\') ++i;
            else if (c == '"') inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJobDepth) return i;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return std::string::npos;
}

// Line and column of a byte offset, for JSON syntax errors.
std::string position(const std::string& text, std::size_t byte) {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return std::to_string(line) + ":" + std::to_string(column);
}

Transform& modelTransform(RenderSettings& s, const RenderJob& job, const std::string& option, std::uint32_t index) {
    std::size_t meshes = std::max<std::size_t>(job.meshes.size(), 2); // the demo has two
    if (index >= meshes)
        throw Error(ErrorKind::Usage, "--" + option + ": mesh index " + std::to_string(index) + " does not exist (0 .. " +
                                          std::to_string(meshes - 1) + ", 0 = the first mesh)");
    if (s.models.size() < meshes) s.models.resize(meshes);
    return s.models[index];
}

} // namespace

void placeBeside(RenderJob& job, const std::string& jobFile) {
    if (jobFile == "-") return; // stdin: relative to the working directory
    const std::filesystem::path directory = std::filesystem::path(jobFile).parent_path();
    if (directory.empty()) return;
    auto place = [&](std::string& path) {
        if (path.empty() || path == "-" || std::filesystem::path(path).is_absolute()) return;
        path = (directory / path).string();
    };
    for (std::string& mesh : job.meshes) place(mesh);
    place(job.weightMap);
    place(job.out);
    place(job.sheet);
}

struct RenderJobOptions::Fields {
    std::vector<CLI::Option*> options; // in the order of fields()
};

RenderJobOptions::RenderJobOptions(CLI::App& command, RenderJob& job) : job_(job), fields_(new Fields) {
    for (const Field& f : fields()) fields_->options.push_back(f.addOption(command, job));
    command.add_option("--job", jobFile_, "Read the options from a JSON job file; options given here override it");
    command.add_flag("--print-job", printJob_, "Print the effective job as JSON and exit, without rendering");
}

RenderJobOptions::~RenderJobOptions() { delete fields_; }

bool RenderJobOptions::printJobRequested() const { return printJob_; }

void RenderJobOptions::applyJobFile() {
    const std::vector<Field>& all = fields();
    for (std::size_t i = 0; i < all.size(); ++i)
        if (all[i].key == "frames" && fields_->options[i]->count() > 0) job_.framesGiven = true;
    if (jobFile_.empty()) return;
    RenderJob fromFile = jobFromJson(readTextInput(jobFile_, "job file", {kMaxJobBytes, kMaxJobBytes}), inputName(jobFile_));
    placeBeside(fromFile, jobFile_);
    for (std::size_t i = 0; i < all.size(); ++i)
        if (fields_->options[i]->count() == 0) all[i].copy(fromFile, job_);
    job_.framesGiven = job_.framesGiven || fromFile.framesGiven;
}

std::uint32_t framesToRender(const RenderJob& job) {
    const bool still = job.meshes.size() == 1 && job.orbit == 0.0f && !job.loop;
    return still && !job.framesGiven ? 1 : job.frames;
}

std::string toJson(const RenderJob& job) {
    json out = json::object();
    for (const Field& f : fields()) out[f.key] = f.write(job);
    return out.dump(2) + "\n";
}

RenderJob jobFromJson(const std::string& text, const std::string& name, std::size_t line) {
    // A job that is one line of a file (a batch) is named by that line, and its positions are on it.
    const std::string where = line > 0 ? name + ":" + std::to_string(line) : name;
    auto at = [&](std::size_t byte) {
        if (line == 0) return name + ":" + position(text, byte);
        return where + ":" + position(text, byte).substr(position(text, byte).find(':') + 1);
    };
    if (std::size_t deep = tooDeep(text); deep != std::string::npos)
        throw Error(ErrorKind::Input, at(deep) + ": values nested more than " + std::to_string(kMaxJobDepth) +
                                          " deep, which no job is");
    json in;
    try {
        in = json::parse(text);
    } catch (const json::parse_error& e) {
        std::string what = e.what();
        std::size_t cut = what.find("syntax error");
        throw Error(ErrorKind::Input, at(e.byte > 0 ? e.byte - 1 : 0) + ": not valid JSON: " +
                                          (cut == std::string::npos ? what : what.substr(cut)));
    } catch (const json::exception& e) {
        // A number too large for a double (1e999), and the like.
        std::string what = e.what();
        std::size_t cut = what.find("] ");
        throw Error(ErrorKind::Input, where + ": not valid JSON: " + (cut == std::string::npos ? what : what.substr(cut + 2)));
    }
    if (!in.is_object()) throw Error(ErrorKind::Input, where + ": a job file holds one JSON object of options");
    RenderJob job;
    for (const auto& [key, value] : in.items()) {
        const Field* match = nullptr;
        for (const Field& f : fields())
            if (f.key == key) match = &f;
        if (!match) {
            std::vector<std::string> keys;
            for (const Field& f : fields()) keys.push_back(f.key);
            const std::string unknown = "'" + cutShort(key) + "'";
            if (std::string close = closestName(key, keys); !close.empty())
                throw Error(ErrorKind::Input, where + ": unknown key " + unknown + ": did you mean '" + close + "'?");
            std::string known;
            for (const std::string& k : keys) known += (known.empty() ? "" : ", ") + k;
            throw Error(ErrorKind::Input, where + ": unknown key " + unknown + " (keys: " + known + ")");
        }
        match->read(value, job, where);
        if (key == "frames") job.framesGiven = true;
    }
    return job;
}

static std::vector<float> readWeightMap(LineReader& in, const std::string& name) {
    std::vector<float> values;
    std::string line;
    std::size_t number = 0;
    while (in.next(line, number)) {
        line = line.substr(0, line.find('#'));
        std::istringstream words(line);
        std::string word;
        while (words >> word) {
            float value = 0.0f;
            auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
            if (ec != std::errc() || ptr != word.data() + word.size() || !(value >= 0.0f && value <= 1.0f))
                throw inputError(name, number, "'" + cutShort(word) + "' is not a number in 0..1");
            values.push_back(value);
        }
    }
    return values;
}

std::vector<float> readWeightMap(const std::string& path) {
    LineReader in(path, "weight map", kWeightMapLimits);
    return readWeightMap(in, inputName(path));
}

std::vector<float> weightMapFromText(const std::string& text, const std::string& name) {
    LineReader in(std::make_unique<std::istringstream>(text), name, "weight map", kWeightMapLimits);
    return readWeightMap(in, name);
}

std::vector<Mesh> loadMeshFiles(const std::vector<std::string>& paths) {
    // Two at a time: a load's serial stages (reading, the text check, triangles and edges, normals) leave a core
    // idle that the other load uses; the fast OBJ reader's parse already runs on every core. Two, not more, so
    // that at most two files' text is in memory at once.
    constexpr std::size_t kAtOnce = 2;
    std::vector<std::optional<Mesh>> meshes(paths.size());
    std::vector<std::exception_ptr> errors(paths.size());
    std::mutex lock;
    std::size_t next = 0, firstFailed = paths.size();
    auto work = [&] {
        for (;;) {
            std::size_t i;
            {
                std::lock_guard<std::mutex> hold(lock);
                // Past a failed file nothing more is started, as if they were read one after another.
                if (next >= firstFailed) return;
                i = next++;
            }
            try {
                meshes[i] = Mesh::load(paths[i]);
            } catch (...) {
                errors[i] = std::current_exception();
                std::lock_guard<std::mutex> hold(lock);
                firstFailed = std::min(firstFailed, i);
            }
        }
    };
    {
        std::vector<std::jthread> helpers;
        for (std::size_t k = 1; k < std::min(kAtOnce, paths.size()); ++k) helpers.emplace_back(work);
        work();
    }
    // The first file in the list that failed, which is the error reading them one by one would give: every file
    // before it was read.
    for (std::exception_ptr& error : errors)
        if (error) std::rethrow_exception(error);
    std::vector<Mesh> out;
    out.reserve(paths.size());
    for (std::optional<Mesh>& mesh : meshes) out.push_back(std::move(*mesh));
    return out;
}

std::vector<Mesh> loadKeyframes(const RenderJob& job, std::vector<std::string>* warnings) {
    if (job.meshes.size() > 64) throw Error(ErrorKind::Usage, "at most 64 keyframes");
    if (job.meshes.empty()) return {Mesh::demoSphere(), Mesh::demoCube()};
    std::vector<Mesh> keyframes = loadMeshFiles(job.meshes);
    if (warnings)
        for (const Mesh& mesh : keyframes)
            for (const std::string& w : mesh.warnings()) warnings->push_back(w);
    if (keyframes.size() == 1) keyframes.push_back(keyframes.front()); // one mesh: a still, or an orbit about it
    return keyframes;
}

MorphSettings toMorphSettings(const RenderJob& job) {
    MorphSettings settings;
    settings.align = Alignment(parseChoice("align", job.align, kAlignmentNames));
    settings.correspondence = CorrespondenceMethod(parseChoice("correspondence", job.correspondence, kCorrespondenceNames));
    settings.normals = NormalMode(parseChoice("normals", job.normals, kNormalNames));
    settings.sweep = SweepAxis(parseChoice("sweep", job.sweep, kSweepNames));
    settings.sweepSoftness = job.sweepSoftness;
    settings.grid = parseGrid("grid", job.grid);
    settings.easing = Easing(parseChoice("easing", job.easing, kEasingNames));
    settings.loop = job.loop;
    if (!job.weightMap.empty()) {
        if (job.sweep != "none")
            throw Error(ErrorKind::Usage, "--sweep and --weight-map both set when each vertex morphs: choose one");
        settings.weightMap = readWeightMap(job.weightMap);
    }
    return settings;
}

namespace {

// A status line on a terminal while the morph is built (the correspondence of two large, different meshes takes
// seconds), rewritten at each stage of the build with the segment and the share done: erased when it was quick,
// else replaced by how long it took and what was built.
class MorphStatus {
public:
    explicit MorphStatus(const RenderJob& job)
        : shown_(!job.quiet && job.meshes.size() >= 2 && ::isatty(STDERR_FILENO)), meshes_(job.meshes.size()),
          start_(std::chrono::steady_clock::now()) {
        if (shown_) std::fprintf(stderr, "vkmorph: building the morph of %zu meshes ...", meshes_);
    }
    // What the library's progress hook is told, or nothing when the line is not shown.
    MorphProgressFn hook() {
        if (!shown_) return {};
        return [this](const MorphProgress& p) {
            std::string where = p.segments > 1 ? "segment " + std::to_string(p.segment + 1) + " of " +
                                                     std::to_string(p.segments) + ", "
                                               : "";
            std::fprintf(stderr, "\r\033[Kvkmorph: building the morph of %zu meshes: %s%s (%.0f %%) ...", meshes_,
                         where.c_str(), p.stage.c_str(), 100.0 * p.fraction);
        };
    }
    ~MorphStatus() {
        if (shown_) std::fputs("\r\033[K", stderr);
    }
    void done(const Morph& morph) {
        if (!shown_) return;
        shown_ = false;
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        std::fputs("\r\033[K", stderr);
        if (seconds >= 1.0)
            std::fprintf(stderr, "vkmorph: morph built in %.1f s: %s\n", seconds, morph.report(0).description.c_str());
    }

private:
    bool shown_;
    std::size_t meshes_;
    std::chrono::steady_clock::time_point start_;
};

} // namespace

Morph prepareMorph(const RenderJob& job, std::vector<std::string>* warnings, std::vector<MeshInfo>* infos) {
    MorphSettings settings = toMorphSettings(job); // options first: a bad one is reported before meshes load
    std::vector<Mesh> keyframes = loadKeyframes(job, warnings);
    if (infos)
        for (const Mesh& mesh : keyframes) infos->push_back(mesh.info());
    MorphStatus status(job);
    Morph morph(std::move(keyframes), settings, status.hook());
    status.done(morph);
    return morph;
}

RenderSettings toRenderSettings(const RenderJob& job) {
    RenderSettings s;
    parseSize("size", job.size, s.width, s.height);
    s.samples = job.msaa;
    s.modes = parseModes("mode", job.mode);
    s.shading = Shading(parseChoice("shading", job.shading, {"gouraud", "flat", "phong"}));
    s.baseColor = parseColor("color", job.color);
    s.baseColor.a = 1.0f;
    s.vertexColors = job.vertexColors;
    s.edgeWidth = job.edgeWidth;
    s.edgeStyle = EdgeStyle(parseChoice("edge-style", job.edgeStyle, {"solid", "dotted"}));
    if (job.edgeColor != "auto") s.edgeColor = parseColor("edge-color", job.edgeColor);
    s.vertexShape = VertexShape(parseChoice("vertex-shape", job.vertexShape, {"none", "circle", "square"}));
    s.vertexSize = job.vertexSize;
    s.vertexColor = parseColor("vertex-color", job.vertexColor);
    s.background = parseColor("background", job.background);

    s.scene.translate = parseVec3("translate", job.translate);
    s.scene.rotateDegrees = parseVec3("rotate", job.rotate);
    s.scene.scale = parseVec3("scale", job.scale);
    std::uint32_t index = 0;
    Vec3 value;
    for (const std::string& text : job.modelTranslate) {
        parseIndexedVec3("model-translate", text, index, value);
        modelTransform(s, job, "model-translate", index).translate = value;
    }
    for (const std::string& text : job.modelRotate) {
        parseIndexedVec3("model-rotate", text, index, value);
        modelTransform(s, job, "model-rotate", index).rotateDegrees = value;
    }
    for (const std::string& text : job.modelScale) {
        parseIndexedVec3("model-scale", text, index, value);
        modelTransform(s, job, "model-scale", index).scale = value;
    }

    s.camera.projection = Projection(parseChoice("projection", job.projection, {"ortho", "perspective"}));
    if (!job.camera.empty()) s.camera.eye = parseVec3("camera", job.camera);
    if (job.view.size() != 2) throw Error(ErrorKind::Usage, "--view: expected yaw,pitch in degrees");
    s.camera.view = {.yawDegrees = job.view[0], .pitchDegrees = job.view[1]};
    if (!(job.fov > 0.0f && job.fov < 180.0f)) throw Error(ErrorKind::Usage, "--fov: must be between 0 and 180 degrees");
    s.camera.fovDegrees = job.fov;
    s.camera.orbitDegrees = job.orbit;
    if (!job.light.empty()) s.light.position = parseVec3("light", job.light);
    s.light.color = parseColor("light-color", job.lightColor);
    s.light.color.a = 1.0f;
    if (job.lightIntensity < 0.0f || job.ambient < 0.0f)
        throw Error(ErrorKind::Usage, "--light-intensity and --ambient must not be negative");
    s.light.intensity = job.lightIntensity;
    s.light.ambient = job.ambient;
    s.raster = rasterSettings();
    s.raster.path = RasterPath(parseChoice("raster", job.raster, {"auto", "graphics", "compute"}));
    return s;
}

} // namespace vkmorph::cli
