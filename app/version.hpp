// What `tpd --version` prints: tpd's version, the git commit it was built from, the build type and the
// versions of the libraries it was compiled against (SUNDIALS, Eigen, HDF5, Boost, toml++, CLI11, json).
#pragma once
#include <string>

namespace tpd::app {

std::string version_text();

}  // namespace tpd::app
