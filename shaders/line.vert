#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

// Edges as Vulkan lines, from the morphed vertices as vertex attributes: one vertex-shader invocation per vertex
// instead of six per edge (see overlay.vert). Only for 1-pixel solid edges, which a line draws as the quad would
// (a 1-pixel rectangle), but for the quad's half-pixel caps.

layout(location = 0) in vec3 position;

layout(push_constant) uniform Push { OverlayParams params; };

void main() {
    vec4 clip = params.viewProjection * vec4(position, 1.0);
    // Pulled slightly toward the camera so that edges on a surface win the depth test against it.
    gl_Position = vec4(clip.xy, clip.z - params.options.x * clip.w, clip.w);
}
