// Readers of the polygon file formats besides OBJ: PLY (ASCII, binary little and big endian), STL (ASCII and
// binary) and OFF (ASCII; COFF, NOFF). Each checks what it reads as the OBJ path does: the first thing wrong is an
// Input error "sourceName:line: problem" (text) or "sourceName: at byte N: problem" (binary), counts a file
// declares are checked against its size before anything is allocated for them, coordinates must be finite
// numbers (read in double precision), indices in range, faces of 3 corners or more.
#pragma once

#include <string>
#include <string_view>

#include "mesh/polygon_mesh.h"

namespace vkmorph {

// Vertex x y z (double), normals nx ny nz, colours red green blue (0..255 integers or 0..1 floats), texture
// coordinates (s t, u v or texture_u texture_v); faces from a list property vertex_indices (or vertex_index).
// Other elements and properties are skipped.
PolygonSoup readPly(std::string_view bytes, const std::string& sourceName);

// Every facet is a triangle of three corners; corners at exactly the same position are one vertex (STL repeats
// them per facet), so the mesh is a connected surface. The facet normals are not used.
PolygonSoup readStl(std::string_view bytes, const std::string& sourceName);

// "OFF" (or "COFF", "NOFF", "CNOFF"), counts, vertices (with colours, normals), faces (colours after them ignored).
PolygonSoup readOff(std::string_view bytes, const std::string& sourceName);

} // namespace vkmorph
