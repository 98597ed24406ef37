// Checks of a case that need the initial packing, run by parse_case after it has read every key: the
// walls enclose the grains (none outside, none cut deeper than max_wall_overlap of its radius) and the
// macro-step holds mechanics steps (dt = time_step_fraction * dt_Rayleigh(r_min)). Each failure is a
// CaseError at the key concerned.
#pragma once
#include <toml++/toml.h>

#include "io/case_file.hpp"

namespace tpd::io {

void check_walls_enclose_grains(const toml::table& doc, const Case& c, const InitialPacking& packing);
// contact.time_step, when set, is at most half the smallest Rayleigh time (as time_step_fraction <= 0.5).
// Rough walls: made with a poured packing, or read with an earlier run's frames, which must hold glued
// grains on exactly the walls the case calls rough.
void check_rough_walls(const toml::table& doc, const Case& c, const InitialPacking& packing);
void check_time_step(const toml::table& doc, const Case& c, const InitialPacking& packing);
void check_macro_step(const toml::table& doc, const Case& c, const InitialPacking& packing);

}  // namespace tpd::io
