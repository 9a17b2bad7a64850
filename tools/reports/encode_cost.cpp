// A report, not a test: what each output format costs a frame, in milliseconds, at one frame size.
//
//     vkmorph_encode_cost [WIDTHxHEIGHT [FRAMES [DIR]]]        (default 512x512, 30 frames, a temporary folder)
//
// Renders the built-in demo morph's frames into memory once, then writes them through vkmorph::FrameWriter as PNG
// frames, animated WebP (lossless, and lossy at quality 75), GIF (plain and dithered), mp4 and webm (where ffmpeg is
// on PATH), timing write() of every frame plus finish() on this thread's clock: the encoder's whole cost, since
// the writer's encoder threads are waited for by finish(). The figures in docs/performance.md come from this.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <vkmorph/vkmorph.hpp>

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    std::uint32_t width = 512, height = 512, frames = 30;
    if (argc > 1 && std::sscanf(argv[1], "%ux%u", &width, &height) != 2) {
        std::fprintf(stderr, "usage: vkmorph_encode_cost [WIDTHxHEIGHT [FRAMES [DIR]]]\n");
        return 2;
    }
    if (argc > 2) frames = std::uint32_t(std::strtoul(argv[2], nullptr, 10));
    const fs::path dir = argc > 3 ? fs::path(argv[3]) : fs::temp_directory_path() / "vkmorph-encode-cost";
    try {
        vkmorph::Engine engine;
        vkmorph::Morph morph({vkmorph::Mesh::demoSphere(), vkmorph::Mesh::demoCube()});
        std::vector<double> times = vkmorph::sequenceTimes(morph, frames);
        vkmorph::Renderer renderer(engine, morph, {.width = width, .height = height});
        std::vector<vkmorph::RgbaImage> images;
        renderer.renderFrames(times, [&](std::size_t, const vkmorph::RgbaImage& frame) { images.push_back(frame); });

        struct Format {
            const char* name;
            std::string out;
            std::optional<float> quality;
            bool dither;
        };
        const Format formats[] = {
            {"PNG frames", (dir / "png/").string(), std::nullopt, false},
            {"WebP lossless", (dir / "morph.webp").string(), std::nullopt, false},
            {"WebP quality 75", (dir / "lossy.webp").string(), 75.0f, false},
            {"GIF", (dir / "morph.gif").string(), std::nullopt, false},
            {"GIF dithered", (dir / "dither.gif").string(), std::nullopt, true},
            {"mp4 (ffmpeg, H.264)", (dir / "morph.mp4").string(), std::nullopt, false},
            {"webm (ffmpeg, VP9)", (dir / "morph.webm").string(), std::nullopt, false},
        };
        std::printf("%u frames of %ux%u on %s\n\n| format | ms a frame | file size |\n|---|---|---|\n", frames, width,
                    height, engine.deviceName().c_str());
        for (const Format& f : formats) {
            fs::remove_all(f.out);
            try {
                auto start = std::chrono::steady_clock::now();
                vkmorph::FrameWriter writer({.out = f.out, .frameCount = frames, .width = width, .height = height,
                                             .quality = f.quality, .dither = f.dither});
                for (std::uint32_t i = 0; i < frames; ++i) writer.write(i, images[i]);
                writer.finish();
                double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
                std::uintmax_t bytes = 0;
                if (fs::is_directory(f.out)) {
                    for (const auto& entry : fs::directory_iterator(f.out)) bytes += entry.file_size();
                } else {
                    bytes = fs::file_size(f.out);
                }
                std::printf("| %s | %.1f | %.0f KiB |\n", f.name, ms / frames, double(bytes) / 1024.0);
            } catch (const vkmorph::Error& e) {
                std::printf("| %s | not measured: %s | |\n", f.name, e.what());
            }
        }
    } catch (const vkmorph::Error& e) {
        std::fprintf(stderr, "vkmorph_encode_cost: %s\n", e.what());
        return e.exitCode();
    }
    return 0;
}
