add_library(tpd_numerics spd_solver.cpp)
target_include_directories(tpd_numerics PUBLIC ${PROJECT_SOURCE_DIR} /usr/include/suitesparse)
target_link_libraries(tpd_numerics PUBLIC Eigen3::Eigen cholmod)
# GCC 12 reports false maybe-uninitialized warnings inside its own AVX-512 intrinsics as Eigen uses them
# under -march=native (GCC bug 105593); everything else stays on.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(tpd_numerics PUBLIC -Wno-maybe-uninitialized)
endif()
