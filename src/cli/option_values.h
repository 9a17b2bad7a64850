// Parsing the values of render options: colours, vectors, sizes, and the names of enumerated choices.
// Each throws a Usage Error that names the option and says what was expected.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vkmorph/vkmorph.hpp"

namespace vkmorph {

// "#rrggbb", "#rrggbbaa", "r,g,b" or "r,g,b,a" with components in 0..1, or "transparent".
Color parseColor(const std::string& option, const std::string& text);

// Exactly three numbers, from "x,y,z" or a list of three.
Vec3 parseVec3(const std::string& option, const std::vector<float>& values);

// WIDTHxHEIGHT, each at least 1.
void parseSize(const std::string& option, const std::string& text, std::uint32_t& width, std::uint32_t& height);

// "INDEX:x,y,z" for per-model transforms: which model (0 = start, 1 = end) and the vector.
void parseIndexedVec3(const std::string& option, const std::string& text, std::uint32_t& index, Vec3& value);

// The index of `text` in `choices`, or a Usage Error listing them.
std::size_t parseChoice(const std::string& option, const std::string& text, const std::vector<std::string>& choices);

// The volume's grid: "auto" (0, MorphSettings::grid's automatic grid) or a whole number of samples in 16..512;
// nullopt for anything else. parseGrid: the same, a Usage Error naming the option for anything else.
std::optional<std::uint32_t> gridValue(const std::string& text);
std::uint32_t parseGrid(const std::string& option, const std::string& text);
inline constexpr const char* kGridExpected = "auto or a whole number of samples in 16..512";
inline constexpr const char* kGridHelp =
    "The volume correspondence's grid: samples along the longest axis, 16..512, or auto (128; 192, then 256, where "
    "the fields' surface misses a closed mesh by over 0.5 % of its diagonal)";

// A number as people write it: 1.5, 0.3, 1e+20 (not 1.500000).
std::string formatNumber(double value);

// The name among `names` that `word` is most likely a slip of (a letter or two off, or its beginning), or "".
std::string closestName(const std::string& word, const std::vector<std::string>& names);

// "surface", "wire", "points", "hidden-line" joined by '+', e.g. "surface+wire"; a Usage Error naming the bad part.
RenderModes parseModes(const std::string& option, const std::string& text);
std::string toString(const RenderModes& modes);

// The names of the morph's choices, in the order of their enums.
extern const std::vector<std::string> kAlignmentNames, kCorrespondenceNames, kNormalNames, kSweepNames, kEasingNames;

// The command-line flag for a setting the library names in an error ("edgeWidth" -> "--edge-width"), or the
// setting itself where no flag sets it.
std::string flagFor(const std::string& setting);
// The error's message in the command line's terms: a setting's name becomes its flag.
std::string describe(const Error& error);

} // namespace vkmorph
