#version 460

// The reference the morph pass is measured against (`vkmorph bench`, row morph-ref): the least a morph of
// positions and normals can do. Each vertex is two RGBA32F texels per shape (position, normal), read from two
// uniform texel buffers, blended, the normal normalised, and written as two vec4 to a storage buffer: 64 bytes
// read and 32 written a vertex, one vertex an invocation, nothing optional.

layout(local_size_x = 256) in;

layout(set = 0, binding = 0) uniform samplerBuffer startShape;
layout(set = 0, binding = 1) uniform samplerBuffer endShape;
struct Vertex {
    vec4 position;
    vec4 normal;
};
layout(std430, set = 0, binding = 2) writeonly buffer Morphed { Vertex morphed[]; };

layout(push_constant) uniform Push {
    float t;
    uint vertexCount;
};

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= vertexCount) return;
    int texel = 2 * int(i);
    vec4 startPosition = texelFetch(startShape, texel), startNormal = texelFetch(startShape, texel + 1);
    vec4 endPosition = texelFetch(endShape, texel), endNormal = texelFetch(endShape, texel + 1);
    morphed[i].position = mix(startPosition, endPosition, t);
    morphed[i].normal = vec4(normalize(mix(startNormal.xyz, endNormal.xyz, t)), 0.0);
}
