// Table I of Vargas & McCarthy, Phys. Rev. E 76, 041301 (2007).
#include "mechanics/material.hpp"

namespace tpd::mechanics {

const std::map<std::string, Material>& builtin_materials() {
  static const std::map<std::string, Material> table = {
      {"glass", Material{"glass", 2500.0, 68.9e9, 0.23, 1.1, 800.0, 9.0e-6, 0.3}},
      {"steel", Material{"steel", 7900.0, 193.0e9, 0.29, 14.7, 477.0, 17.5e-6, 0.3}},
  };
  return table;
}

}  // namespace tpd::mechanics
