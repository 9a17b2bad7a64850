// A report, not a test: the morph pass against the reference morph (`vkmorph bench`'s row morph-ref), one after
// the other in one process, so that both see the same machine.
//
//     vkmorph_morph_cost [VERTICES [PAIRS]]        (default 1000000 vertices, 20 pairs)
//
// Each pair is one morph pass (MorphPass::record between GPU timestamps, a submission of its own, as the renderer's
// morph stage is timed) and one reference morph (MorphReference::measure), each also timed by the process's CPU
// clock (user + sys of every thread, lavapipe's workers included) around its submission. On a machine shared with
// other work the CPU time is the steadier of the two: time-sharing stretches the GPU (wall) time of either run, not
// the work each does. Prints the medians and the median over the pairs of reference / pass.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <vector>

#include "gpu/context.h"
#include "gpu/frame_commands.h"
#include "gpu/timestamps.h"
#include "render/morph_pass.h"
#include "render/morph_reference.h"

namespace {

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

double processCpuMs() {
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return double(now.tv_sec) * 1e3 + double(now.tv_nsec) * 1e-6;
}

// Two shapes of `vertices` vertices: points on a line and on another, unit normals along z and y.
vkmorph::MeshData shape(std::size_t vertices, bool second) {
    vkmorph::MeshData mesh;
    mesh.source = second ? "end" : "start";
    mesh.positions.reserve(vertices);
    mesh.normals.reserve(vertices);
    for (std::size_t v = 0; v < vertices; ++v) {
        float x = 0.001f * float(v);
        mesh.positions.push_back(second ? glm::vec3(1.0f, x, 3.0f) : glm::vec3(x, 1.0f, 2.0f));
        mesh.normals.push_back(second ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f));
    }
    return mesh;
}

} // namespace

int main(int argc, char** argv) {
    const std::size_t vertices = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1000000;
    const int pairs = argc > 2 ? std::atoi(argv[2]) : 20;
    if (vertices == 0 || vertices > 0xffffffffu || pairs < 1) {
        std::fprintf(stderr, "usage: vkmorph_morph_cost [VERTICES [PAIRS]]\n");
        return 2;
    }
    try {
        vkmorph::gpu::Context context;
        vkmorph::MorphPass pass(context, shape(vertices, false), shape(vertices, true));
        vkmorph::MorphReference reference(context, std::uint32_t(vertices));
        vkmorph::gpu::FrameCommands commands(context);
        vkmorph::gpu::Timestamps clock(context, 1);
        auto morph = [&](float t, double& cpuMs) {
            VkCommandBuffer cmd = commands.begin();
            clock.begin(cmd, 0);
            pass.record(cmd, t);
            clock.end(cmd, 0);
            const double start = processCpuMs();
            commands.submitAndWait();
            cpuMs = processCpuMs() - start;
            return clock.milliseconds(0);
        };
        double cpuMs = 0;
        morph(0.5f, cpuMs); // warm-up: the first use compiles
        reference.measure(0.5f);
        std::vector<double> passMs, passCpu, referenceMs, referenceCpu, share, cpuShare;
        for (int n = 0; n < pairs; ++n) {
            const float t = (float(n % 16) + 0.5f) / 16.0f;
            passMs.push_back(morph(t, cpuMs));
            passCpu.push_back(cpuMs);
            const double start = processCpuMs();
            referenceMs.push_back(reference.measure(t));
            referenceCpu.push_back(processCpuMs() - start);
            share.push_back(referenceMs.back() / passMs.back());
            cpuShare.push_back(referenceCpu.back() / passCpu.back());
        }
        std::printf("%zu vertices, %d pairs: morph pass %.2f ms (CPU %.2f ms), reference %.2f ms (CPU %.2f ms); "
                    "reference / pass %.0f %% (CPU %.0f %%)\n",
                    vertices, pairs, median(passMs), median(passCpu), median(referenceMs), median(referenceCpu),
                    100 * median(share), 100 * median(cpuShare));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "vkmorph_morph_cost: %s\n", e.what());
        return 1;
    }
    return 0;
}
