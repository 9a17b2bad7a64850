// The checking pass over an OBJ file's text, line by line, before tinyobjloader parses it. tinyobjloader knows no
// line numbers and reads `3.1+e2` as 3.1 or `f 1 x 3` as a face of vertex 1, 0 and 3, so every element line is
// checked here first, and the first thing wrong is reported as "file:line: problem".
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace vkmorph {

struct ObjScan {
    std::size_t positionCount = 0;      // `v` lines
    std::size_t texcoordCount = 0;      // `vt` lines
    std::size_t normalCount = 0;        // `vn` lines
    std::size_t coloredPositions = 0;   // `v` lines with r g b after x y z
    // x y z of every `v` line, in double precision (tinyobjloader's are floats): the loader centres a mesh far
    // from the origin before its positions become floats.
    std::vector<double> positions;

    // Vertices per `f` line, in file order. tinyobjloader keeps this in an unsigned char, so a face of more than
    // 255 vertices comes back with the wrong count; this one is right.
    std::vector<std::uint32_t> faceSizes;
    // The `l` and `p` elements, their indices resolved (0-based). Read here because tinyobjloader loses them
    // when a `g` line follows and repeats them across `usemtl` lines.
    std::vector<std::uint32_t> lineSizes;
    std::vector<std::uint32_t> lineVertices;
    std::vector<std::uint32_t> pointVertices;

    // tinyobjloader must be given cleanObjText(): the text has `\` line continuations or comments at the end of
    // element lines, which it does not understand, or numbers it computes wrongly (`0e500`).
    bool needsCleanText = false;
};

// Throws an Input error "sourceName:line: problem" at the first line that is wrong, and "no vertices" for a
// file without a `v` line.
ObjScan scanObj(std::string_view text, const std::string& sourceName);

// The text with continuations joined, comments after element lines removed and the numbers tinyobjloader would
// compute wrongly written as the doubles they are.
std::string cleanObjText(std::string_view text);

} // namespace vkmorph
