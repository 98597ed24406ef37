// Small scenes built in code for the unit tests: one or two grains of a Table I material, walls.
#pragma once
#include "mechanics/contact_law.hpp"
#include "mechanics/mechanics_system.hpp"
#include "mechanics/material.hpp"

namespace tpd::test {

inline mechanics::Material glass() { return mechanics::builtin_materials().at("glass"); }
inline mechanics::Material steel() { return mechanics::builtin_materials().at("steel"); }

// A system whose contact table has the particle material in row 0 and `walls` rigid walls after it,
// all with restitution e and friction mu.
inline mechanics::MechanicsSystem make_system(const mechanics::Material& m, double e, double mu,
                                              mechanics::ForceModel model, std::size_t walls = 0,
                                              double skin = 1e-4) {
  mechanics::MechanicsSystem s(model, skin);
  const std::size_t rows = 1 + walls;
  std::vector<mechanics::PairLaw> laws(rows * rows);
  mechanics::ContactTable table(rows, std::move(laws));
  table.at(0, 0) = mechanics::combine(&m, &m, e, mu);
  for (std::size_t w = 1; w < rows; ++w) table.at(0, w) = table.at(w, 0) = mechanics::combine(&m, nullptr, e, mu);
  s.laws = std::move(table);
  return s;
}

inline mechanics::PlaneWall plane(const char* name, mechanics::Vec3 point, mechanics::Vec3 normal,
                                  std::uint16_t law_index) {
  mechanics::PlaneWall w;
  w.name = name;
  w.point = point;
  w.normal = normal;
  w.law_index = law_index;
  return w;
}

}  // namespace tpd::test
