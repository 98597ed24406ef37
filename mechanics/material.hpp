// Grain and wall materials: the properties of the paper's Table I (Vargas & McCarthy 2007), in SI.
// Glass and steel ship with the program; a case may define more or override a field.
#pragma once
#include <map>
#include <string>

namespace tpd::mechanics {

struct Material {
  std::string name;
  double density = 0.0;            // [kg/m^3]
  double youngs_modulus = 0.0;     // [Pa]
  double poisson_ratio = 0.0;      // [-]
  double conductivity = 0.0;       // [W/(m K)]
  double heat_capacity = 0.0;      // [J/(kg K)]
  double thermal_expansion = 0.0;  // [1/K] linear coefficient beta
  double friction = 0.0;           // [-] Coulomb coefficient mu

  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }  // [Pa]
};

// The materials of Table I, keyed by name ("glass", "steel").
const std::map<std::string, Material>& builtin_materials();

}  // namespace tpd::mechanics
