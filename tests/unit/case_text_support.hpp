// The base case text of the case-file tests and two helpers: a replacement that must find its text, and
// the error message of parsing a text ("" if it parsed).
#pragma once
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/case_error.hpp"
#include "io/case_file.hpp"

namespace tpd::test {

inline const std::string base = R"(name = "t"
dimension = 2
effects = ["contact", "friction", "gravity"]

[gravity]
acceleration = [0.0, -9.81, 0.0]

[contact]
restitution = 0.5

[particles]
material = "steel"
count = 20
diameter = 3.0e-3

[particles.lattice]
spacing = 3.2e-3
region_min = [0.0, 0.0, 0.0]
region_max = [0.03, 0.1, 0.0]

[[walls]]
name = "bottom"
point = [0.0, 0.0, 0.0]
normal = [0.0, 1.0, 0.0]

[[stages]]
name = "fall"
type = "run"
duration = 0.001
)";

inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The error message of parsing `text`, or "" if it parsed.
inline std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    io::parse_case(text, "case.toml", overrides);
  } catch (const io::CaseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace tpd::test
