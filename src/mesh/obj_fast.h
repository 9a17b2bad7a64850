// The fast OBJ reader: one pass over the text, split across the cores, for the files that are plain geometry.
//
// It reads what it can read exactly as the checking pass and tinyobjloader together read it (obj_scan.h,
// obj_loader.cpp): `v`, `vt`, `vn`, `f`, `l` and `p` lines whose numbers and indices are all valid, other lines
// skipped. It gives up (returns nothing) at the first thing it does not handle: anything the checking pass would
// reject, and the rare forms it leaves to that pass (line continuations, comments after elements, a lone carriage
// return, numbers past the range of a float or below that of a double, `+` before an index). The loader then reads the file the
// careful way, which reports the problem with its file and line, so every error message comes from one place.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "mesh/obj_build.h"

namespace vkmorph {

struct ObjFastResult {
    ObjElements elements;
    std::string materialLines; // the file's `mtllib` lines, for tinyobjloader to read the libraries they name
};

// Each thread reads at least this much of the text: below it a second thread costs more than it saves.
inline constexpr std::size_t kObjFastPieceBytes = std::size_t{4} << 20;

// `text` as decodeObjText returns it. Uses up to `threads` threads (0: one per core), each on a piece of at least
// `pieceBytes` (the tests make it small to read small files in many pieces).
std::optional<ObjFastResult> readObjFast(std::string_view text, unsigned threads = 0,
                                         std::size_t pieceBytes = kObjFastPieceBytes);

} // namespace vkmorph
