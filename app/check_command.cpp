// `tpd check CASE.toml`: the case read and its scene built, nothing run or written; what it holds in a few
// lines, or the first error in it (exit 2).
#include <algorithm>
#include <iostream>
#include <string>

#include "app/run_command.hpp"
#include "coupling/scene.hpp"
#include "io/case_error.hpp"
#include "io/case_file.hpp"

namespace tpd::app {

int check_case(const RunOptions& options) {
  try {
    const io::Case c = io::load_case(options.case_file, options.overrides);
    const coupling::Scene scene = coupling::build_scene(c);
    const mechanics::MechanicsSystem& s = scene.mechanics;
    std::string effects;
    for (std::size_t k = 0; k < static_cast<std::size_t>(model::Effect::count_); ++k)
      if (c.effects.test(k)) effects += (effects.empty() ? "" : ", ") + std::string(model::effect_name(static_cast<model::Effect>(k)));
    std::cout << options.case_file << ": ok\n  case " << c.name << ", " << c.dimension << "D, effects: " << effects
              << "\n  " << s.particles.size() << " particles"
              << (s.particles.glued() ? " (" + std::to_string(s.particles.glued()) + " glued to rough walls)" : std::string())
              << ", " << s.walls.count() << " walls, " << c.stages.size()
              << " stages, dt = " << s.dt << " s\n";
    if (c.particles.materials.size() > 1) {
      std::cout << "  materials:";
      for (std::size_t m = 0; m < c.particles.materials.size(); ++m)
        std::cout << (m ? "," : "") << " " << c.particles.materials[m] << " "
                  << std::count(s.particles.material.begin(), s.particles.material.end(), m);
      std::cout << " grains\n";
    }
    if (scene.thermal) {
      std::cout << "  conduction: " << scene.thermal->integrator->describe() << ", "
                << scene.thermal->network.edges.size() << " conducting contacts now\n";
    }
    return 0;
  } catch (const io::CaseError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
}

}  // namespace tpd::app
