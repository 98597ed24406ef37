add_library(tpd_numerics spd_solver.cpp hypre_solver.cpp mpi_session.cpp)
target_include_directories(tpd_numerics PUBLIC ${PROJECT_SOURCE_DIR} /usr/include/suitesparse)
target_link_libraries(tpd_numerics PUBLIC Eigen3::Eigen cholmod)
if(TPD_MPI)
  target_compile_definitions(tpd_numerics PUBLIC TPD_HAVE_MPI)
  target_include_directories(tpd_numerics PUBLIC ${HYPRE_INCLUDE_DIR})
  target_link_libraries(tpd_numerics PUBLIC MPI::MPI_CXX ${HYPRE_LIBRARY})
endif()
# GCC 12 reports false maybe-uninitialized warnings inside its own AVX-512 intrinsics as Eigen uses them
# under -march=native (GCC bug 105593); everything else stays on.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(tpd_numerics PUBLIC -Wno-maybe-uninitialized)
endif()
