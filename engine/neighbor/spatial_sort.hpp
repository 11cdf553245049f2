// Spatial order of the particles (Morton / Z-order), for cache locality: particles close in space
// get close indices, so a pair loop over a neighbour list reads partners that are already in
// cache. CellBinner applies it at list rebuilds (ParticleStore::permute, then every engine's
// Engine::reordered hook); nothing else depends on it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/core/box.hpp"

namespace mdsph {

// 63-bit Morton key of cell (a, b, c), each coordinate below 2^21: bits interleaved a b c.
std::uint64_t morton_key(std::uint32_t a, std::uint32_t b, std::uint32_t c);

// The Morton order of x: order[k] = the index of the particle that goes to position k. Positions
// are wrapped into the box along its periodic axes, then quantised on one isotropic grid of 2^21
// steps over the largest extent (the box along periodic axes, the particles' bounding box along
// the others). Ties keep the current order (stable), so sorting a sorted set gives the identity.
std::vector<std::size_t> morton_order(const Box& box, const std::vector<Vec3>& x);

}  // namespace mdsph
