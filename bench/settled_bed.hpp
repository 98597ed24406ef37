// The beds the benchmarks run on: a monodisperse hcp stack of glass grains (d = 2 mm, Table I) in a
// square box of rigid walls, compressed by gravity; optionally with fines (tiny grains, each touching
// one coarse grain) that make the heat equation stiff.
#pragma once
#include <cstddef>

#include "io/case_file.hpp"
#include "mechanics/mechanics_system.hpp"

namespace tpd::bench {

// The bed of n grains as a case: effects contact, friction, gravity; dt = 1e-7 s; one short run stage.
io::Case settled_bed_case(std::size_t n);

// n grains, relaxed for `relax_steps` steps of 1e-7 s with local damping.
mechanics::MechanicsSystem settled_glass_bed(std::size_t n, std::size_t relax_steps = 500);

// Adds about `count` fines of radius r_fine [m], each overlapping one coarse grain by 1 % of r_fine and
// touching nothing else. Returns how many were placed.
std::size_t add_fines(mechanics::MechanicsSystem& s, std::size_t count, double r_fine, unsigned seed);

}  // namespace tpd::bench
