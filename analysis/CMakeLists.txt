add_library(tpd_analysis force_statistics.cpp observed_order.cpp packing_measures.cpp bed_study.cpp mittag_leffler.cpp relaxation_fit.cpp cylinder_packing.cpp crystalline_order.cpp bed_order.cpp)
target_include_directories(tpd_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tpd_analysis PUBLIC Eigen3::Eigen)
# The same GCC 12 false positive as in thermal/ (bug 105593) inside Eigen's AVX-512 code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(tpd_analysis PRIVATE -Wno-maybe-uninitialized)
endif()
