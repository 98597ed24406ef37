add_library(tpd_analysis force_statistics.cpp packing_measures.cpp bed_study.cpp)
target_include_directories(tpd_analysis PUBLIC ${PROJECT_SOURCE_DIR})
