add_library(tpd_thermal conductance_network.cpp heat_operator.cpp shifted_laplacian.cpp cvode_integrator.cpp
            explicit_integrators.cpp rosenbrock4_integrator.cpp thermal_integrator.cpp thermal_state.cpp
            cvode_ranks_integrator.cpp)
# Boost 1.74 uBLAS (rosenbrock4) does not compile as C++20.
set_source_files_properties(rosenbrock4_integrator.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
target_link_libraries(tpd_thermal PUBLIC tpd_mechanics tpd_numerics Eigen3::Eigen Boost::headers
  SUNDIALS::cvodes SUNDIALS::nvecserial SUNDIALS::sunlinsolklu SUNDIALS::sunmatrixsparse SUNDIALS::sunmatrixdense
  SUNDIALS::sunlinsolspgmr)
if(TPD_MPI)
  target_link_libraries(tpd_thermal PUBLIC SUNDIALS::nvecparallel)
endif()
