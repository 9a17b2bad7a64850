// Parsing the values of render options: colours, vectors, sizes, and the names of enumerated choices.
// Each throws a Usage Error that names the option and says what was expected.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace vkmorph {

// "#rrggbb", "#rrggbbaa", "r,g,b" or "r,g,b,a" with components in 0..1, or "transparent".
glm::vec4 parseColor(const std::string& option, const std::string& text);

// Exactly three numbers, from "x,y,z" or a list of three.
glm::vec3 parseVec3(const std::string& option, const std::vector<float>& values);

// WIDTHxHEIGHT, each at least 1.
void parseSize(const std::string& option, const std::string& text, std::uint32_t& width, std::uint32_t& height);

// "INDEX:x,y,z" for per-model transforms: which model (0 = start, 1 = end) and the vector.
void parseIndexedVec3(const std::string& option, const std::string& text, std::uint32_t& index, glm::vec3& value);

// The index of `text` in `choices`, or a Usage Error listing them.
std::size_t parseChoice(const std::string& option, const std::string& text, const std::vector<std::string>& choices);

} // namespace vkmorph
