add_library(tpd_thermal conductance_network.cpp heat_operator.cpp spd_solver.cpp cvode_integrator.cpp
            explicit_integrators.cpp rosenbrock4_integrator.cpp thermal_integrator.cpp)
# Boost 1.74 uBLAS (rosenbrock4) does not compile as C++20.
set_source_files_properties(rosenbrock4_integrator.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
target_include_directories(tpd_thermal PUBLIC /usr/include/suitesparse)
target_link_libraries(tpd_thermal PUBLIC tpd_mechanics Eigen3::Eigen Boost::headers
  SUNDIALS::cvodes SUNDIALS::nvecserial SUNDIALS::sunlinsolklu SUNDIALS::sunmatrixsparse SUNDIALS::sunmatrixdense
  SUNDIALS::sunlinsolspgmr cholmod)
# GCC 12 reports false maybe-uninitialized warnings inside its own AVX-512 intrinsics as Eigen uses them
# under -march=native (GCC bug 105593); everything else stays on.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(tpd_thermal PUBLIC -Wno-maybe-uninitialized)
endif()
