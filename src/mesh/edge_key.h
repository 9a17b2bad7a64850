#pragma once
// An edge between two vertices as one 64-bit key, for sorting, hashing and binary search.
#include <cstdint>

namespace vkmorph {

// The edge from u to v: (u, v) and (v, u) are different keys.
constexpr std::uint64_t directedKey(std::uint32_t u, std::uint32_t v) { return (std::uint64_t{u} << 32) | v; }

// The edge between u and v, either way round: the smaller index in the high half.
constexpr std::uint64_t edgeKey(std::uint32_t u, std::uint32_t v) {
    return u < v ? directedKey(u, v) : directedKey(v, u);
}

} // namespace vkmorph
