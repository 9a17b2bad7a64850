#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(constant_id = SPEC_OVERLAY_KIND) const uint kind = OVERLAY_EDGES;

layout(location = 0) noperspective in vec2 local;

layout(push_constant) uniform Push { OverlayParams params; };

layout(location = 0) out vec4 color;

void main() {
    if (kind == OVERLAY_EDGES) {
        float dash = params.sizing.y;
        // Dotted: dashes and gaps of equal length, counted from the edge's start.
        if (dash > 0.0 && mod(local.x, 2.0 * dash) >= dash) discard;
    } else if (params.options.y > 0.5 && dot(local, local) > 1.0) {
        discard; // round marker
    }
    color = params.color;
}
