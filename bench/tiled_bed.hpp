// The scaling benchmark's bed: a poured and settled block (the last frame of a run of
// cases/bench/scaling_bed_settle_3d.toml) mirrored across its side walls x = L_x and y = L_y into a grid of
// blocks. A grain's contact with a side wall becomes a contact with its mirror image of the same normal
// force (two grains have half a rigid wall's E*, R* = r/2 and the overlap 2 d: 4/3 (E*_w/2) sqrt(r d) 2 d),
// so every N has the block's contacts per grain; the hcp stack of settled_bed.hpp does not. The walls must
// be rigid (no material) for that: a glass wall's E* is a grain pair's, and its mirror would push twice as hard.
#pragma once
#include <cstddef>
#include <string>
#include <utility>

#include "mechanics/mechanics_system.hpp"

namespace tpd::bench {

// The grid of `blocks` blocks closest to a square: (along x, along y), x >= y.
std::pair<std::size_t, std::size_t> block_grid(std::size_t blocks);

// `blocks` mirrored copies of the block in `frames` (its last frame, settled against rigid walls) in the box
// of rigid walls around them, Hertz-Mindlin with friction (glass, restitution 0.5), gravity, dt = 1e-7 s, skin 0.2 mm (the peer
// benchmark's settings); the neighbour list is built.
mechanics::MechanicsSystem tiled_bed(const std::string& frames, std::size_t blocks);

}  // namespace tpd::bench
