// The volumetric morph's data: signed distance fields of both meshes on one grid over the union of their bounds,
// negative inside, and the surface a blend of them bounds (surface nets). The device blends and polygonises the
// same fields per frame (render/volume_pass); polygonise() here is the same algorithm on the CPU, vertex for
// vertex and triangle for triangle, for export, measurement and tests.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/mesh.h"

namespace vkmorph {

// MorphSettings::grid's value for a grid chosen by chooseVolumeGrid (volume_grid.h), buildCorrespondence's default.
inline constexpr std::uint32_t kAutoVolumeGrid = 0;
// Samples along the longest axis of the grid that the automatic grid starts from.
inline constexpr std::uint32_t kDefaultVolumeGrid = 128;
// blendCaps' reach, in cells. At least sqrt(3): every corner of a cell the surface passes through is within that of
// it, so the caps leave the fields' surface at t = 0 and t = 1 (positions and normals) as it is.
inline constexpr float kBlendReach = 2.0f;
// removeSpecks' reach in the middle of a morph, in samples (see speckReach), and the most it takes.
inline constexpr std::uint32_t kSpeckReach = 3; // SPECK_REACH_MOST in shaders/shared.h
// VolumeField::owner where a sample is outside the field.
inline constexpr std::uint32_t kNoOwner = 0xffffffffu; // VOLUME_NO_OWNER in shaders/shared.h

struct VolumeField {
    std::uint32_t nx = 0, ny = 0, nz = 0; // samples per axis; sample (i, j, k) is at origin + cell * (i, j, k)
    glm::vec3 origin{0.0f};
    float cell = 0.0f;
    std::vector<float> a, b; // signed distance to A and to B at each sample, i + nx * (j + ny * k)
    // A bit per 32 samples (word w holds samples 32 w .. 32 w + 31; bit w % 32 of entry w / 32): set where some
    // blend could change sign in the cells and edges of those samples (a and b differ in sign at a corner, or the
    // corners differ). Clear words make nothing at any t, and the device skips them.
    std::vector<std::uint32_t> liveWords;
    double seconds = 0;      // how long building took
    // Room the device needs for a frame's surface: the most vertices and quads at t = 0, 1/4, ..., 1, with half
    // as much again to spare (a frame that makes more draws what fits).
    std::size_t vertexCapacity = 0, quadCapacity = 0;
    float reach = 0.0f;      // blendCaps' reach: kBlendReach cells (0: the plain linear blend)
    std::uint32_t speckReach = 0; // speckReach's most: kSpeckReach samples (0: specks are kept)
    // A bit per sample (as liveWords, a word per 32 samples): the samples of each field's own specks (removeSpecks
    // on a and on b at kSpeckReach), which removeSpecks keeps. Empty: none.
    std::vector<std::uint32_t> keep;
    // The inputs' own parts, which removeFragments keeps: a sample inside a belongs to a part of a's inside
    // (owner[s]), one inside b to a part of b's (owner[sampleCount() + s]); kNoOwner elsewhere. A part is the
    // samples of one piece of the mesh (triangles joined through shared corners, corners at one position one; a
    // sample's piece is its nearest bounding triangle's) joined through cells, so a mesh's separate pieces are
    // separate parts even where their insides touch. Parts are numbered 0 .. ownerCount - 1 over both fields, in
    // the order of their first samples. Empty: fragments are kept.
    std::vector<std::uint32_t> owner;
    std::uint32_t ownerCount = 0;

    std::size_t sampleCount() const { return std::size_t(nx) * ny * nz; }
};

// Both fields on a grid of `grid` samples along the longest axis of the union of a's and b's bounds (2 cells of
// margin each side), cubic cells. The sign is the generalized winding number's (inside where |w| > 1/2: a piece
// wound inside out counts too; the distance times 1 - 2 |w| stretched and clamped to [-1, 1], which is -d or d off
// a closed surface and passes through 0 smoothly across an opening), so open, multi-piece and non-manifold meshes
// get a closed inside; the distance is to the triangles that bound the inside (not those inside it on both sides),
// exact (closest point on them) within a band about each surface and wherever the two fields' signs differ, where a
// blend's zero set passes, and interpolated from a coarser lattice of exact values elsewhere; each input's parts
// (VolumeField::owner) are found too. Throws an Input Error naming a mesh without triangles.
VolumeField buildVolumeField(const MeshData& a, const MeshData& b, std::uint32_t grid = kDefaultVolumeGrid);

// The closed surface where (1 - t) a + t b = 0 (a and b capped as blendCaps says; between the ends with its specks
// and fragments taken out: removeSpecks, removeFragments), by surface nets: a vertex in each cell whose corners
// change sign, at the mean of the crossings on its edges, with the normal of the trilinear field there; a quad (two
// triangles, counter-clockwise from outside) across each grid edge that changes sign. Vertices in the order of their
// cells, quads in the order of their edges' lower samples (x, y, then z edges), as the device makes them.
MeshData polygonise(const VolumeField& field, float t);

// The most of each field's outside distance (positive values) the blend at t reads: reach / t^2 of a's and
// reach / (1 - t)^2 of b's (no bound at the end the field belongs to). A linear blend wears a part of one shape
// that the other does not overlap away at t = r / (r + D) (r its depth, D its distance from the other shape), so
// a thin part far off went in the first frames after its end and the other shape's thin parts came only in the
// last; read this way, at most about reach * t / (1 - t)^3 of the one is worn off near t = 0 (reach * (1 - t) /
// t^3 of the other grown near t = 1), and from the middle on the bound is far past where the surface is.
struct BlendCaps {
    float a, b;
};
BlendCaps blendCaps(float reach, float t);

// A frame's small pieces and bubbles: the samples of one sign joined through cells (each to its 26 neighbours:
// surface nets join two samples of a cell into one surface) into a piece that lies within Chebyshev distance
// `reach` - 1 of one of them whose blend is within `reach` cells of 0 change sign (the blend negated), a bubble's
// only where it does not reach off the grid, and a piece with a sample in field.keep (an input's own speck) not at
// all. (A blend of distances is a distance: a sample farther from 0 than that has no sample of the other sign within
// the reach, so it is no speck's.) The piece's surface goes and nothing
// else changes: every cell with a corner in the piece has only corners of the other sign left (a corner of the
// piece's sign would have joined it), every other cell keeps its corners, and the surface stays closed. The
// largest piece that goes is 2 reach - 1 samples across (up to 2 reach cells of surface). 0 changes nothing; the
// reach is at most kSpeckReach.
void removeSpecks(const VolumeField& field, std::vector<float>& blend, std::uint32_t reach);

// A frame's fragments: where a part of an input wears away (or grows in) unevenly, the blend's inside can break
// into pieces that are no input's piece, like a thin leg's lower half, pinched off at its thinnest where the blend
// erodes it by the same depth all along. Every part of each input (VolumeField::owner) keeps the piece of the
// blend's inside (its samples joined through cells, as removeSpecks joins them) that holds its deepest sample in the
// blend (the most negative value among the part's samples inside it; of equal ones, the lowest index); every other
// piece changes sign (the blend negated). So each piece of a frame is the continuation of some part of an input
// (a separate piece of the mesh, like the truck's wheels, stays as long as the blend has it), and the surface stays
// closed (the piece's neighbours are all outside). Nothing changes at t = 0 or 1, where every piece of the blend is
// a field's own; nothing where field.owner is empty.
void removeFragments(const VolumeField& field, std::vector<float>& blend);

// removeSpecks' reach at t for a field whose speckReach is `most`: 0 at the ends and within 1 / (4 most) of the
// way from them, one more every 1 / (4 most) of the way, `most` from a quarter of the way to three quarters.
std::uint32_t speckReach(std::uint32_t most, float t);

// The volume a closed, outward-wound surface encloses (the divergence theorem over its triangles).
double enclosedVolume(const MeshData& surface);

// Vertices and quads of the surface at t, without making it (for the device's buffer sizes).
struct SurfaceNetCounts {
    std::size_t vertices = 0, quads = 0;
};
SurfaceNetCounts countSurfaceNet(const VolumeField& field, float t);

} // namespace vkmorph
