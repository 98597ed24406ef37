// The two choices of the operator split (physics.md section 5) a case makes when its grains expand: the
// splitting (Lie: T, expansion, mechanics, graph; Strang: its symmetric midpoint form) and how the
// mechanics answers the new radii (quasi-static relaxation to equilibrium, or dynamics over the macro-step).
// Read once from the case into these enums; the schedule (coupling/schedule.hpp) turns them into steps.
#pragma once
#include <string>

namespace tpd::model {

enum class Splitting { lie, strang };
enum class MechanicsMode { quasi_static, dynamic };

inline std::string name_of(Splitting s) { return s == Splitting::strang ? "strang" : "lie"; }
inline std::string name_of(MechanicsMode m) { return m == MechanicsMode::dynamic ? "dynamic" : "quasi_static"; }

}  // namespace tpd::model
