// A wall's temperature program T_w(t): isothermal at `temperature`, then at each step's temperature from
// its time on (run time, the clock of summary.json's simulated_time).
#pragma once
#include <utility>
#include <vector>

namespace tpd::thermal {

struct TemperatureProgram {
  double temperature = 0.0;                      // [K]
  std::vector<std::pair<double, double>> steps;  // ([s], [K]) in increasing time
  double at(double t) const {                    // [K] the temperature in force at time t
    double value = temperature;
    for (const auto& [time, temp] : steps)
      if (t >= time) value = temp;
    return value;
  }
};

}  // namespace tpd::thermal
