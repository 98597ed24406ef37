// The version text from the build's definitions (app/CMakeLists.txt) and the libraries' version macros;
// HDF5's is the library's at run time as well, which a shared library can make differ from the headers'.
#include "app/version.hpp"

#include <CLI/Version.hpp>
#include <Eigen/Core>
#include <H5public.h>
#include <boost/version.hpp>
#include <nlohmann/json.hpp>
#include <sundials/sundials_config.h>
#include <toml++/impl/version.h>

#include <sstream>

#include "app/git_commit.hpp"
#include "numerics/mpi_session.hpp"

namespace tpd::app {

std::string version_text() {
  unsigned major = 0, minor = 0, release = 0;
  H5get_libversion(&major, &minor, &release);
  std::ostringstream o;
  o << "tpd " << TPD_VERSION << " (git " << TPD_GIT_COMMIT << ", " << TPD_BUILD_TYPE << " build)\n"
    << "SUNDIALS " << SUNDIALS_VERSION << ", Eigen " << EIGEN_WORLD_VERSION << '.' << EIGEN_MAJOR_VERSION << '.'
    << EIGEN_MINOR_VERSION << ", HDF5 " << major << '.' << minor << '.' << release << ", Boost "
    << BOOST_VERSION / 100000 << '.' << BOOST_VERSION / 100 % 1000 << '.' << BOOST_VERSION % 100 << ", toml++ "
    << TOML_LIB_MAJOR << '.' << TOML_LIB_MINOR << '.' << TOML_LIB_PATCH << ", CLI11 " << CLI11_VERSION
    << ", nlohmann_json " << NLOHMANN_JSON_VERSION_MAJOR << '.' << NLOHMANN_JSON_VERSION_MINOR << '.'
    << NLOHMANN_JSON_VERSION_PATCH << "\n"
    << numerics::mpi_libraries();
  return o.str();
}

}  // namespace tpd::app
