// The reference the morph pass is measured against: the least a morph of positions and normals can do on the
// device (shaders/morph_reference.comp: two shapes as texel buffers, o = mix(a, b, t), normals normalised, written
// to a storage buffer), timed the way the morph pass's own stage is (GPU timestamps, a submission of its own).
// `vkmorph bench` runs it beside its rows at the same vertex counts (row morph-ref).
#pragma once

#include <cstdint>

#include "gpu/buffer.h"
#include "gpu/frame_commands.h"
#include "gpu/pipeline.h"
#include "gpu/texel_buffers.h"
#include "gpu/timestamps.h"

namespace vkmorph {

class MorphReference {
public:
    // Both shapes filled with arbitrary unit normals and positions. A Usage Error past what the device's texel
    // buffer and storage buffer ranges hold (see fits).
    MorphReference(gpu::Context& context, std::uint32_t vertices);

    // Whether `vertices` fit the reference's descriptors on this device (the morph pass itself has no such limit).
    static bool fits(const gpu::Context& context, std::uint64_t vertices);

    // One morph at t, in milliseconds of GPU time.
    double measure(float t);

    static constexpr double kBytesPerVertex = 96; // two vec4 read from each shape, two written

private:
    gpu::Context* context_;
    std::uint32_t vertices_;
    gpu::Buffer start_, end_, morphed_;
    gpu::TexelBufferSet set_;
    gpu::Pipeline pipeline_;
    gpu::FrameCommands commands_;
    gpu::Timestamps clock_;
};

} // namespace vkmorph
