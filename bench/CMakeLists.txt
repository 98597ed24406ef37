add_library(tpd_bench mechanics_bench.cpp)
target_link_libraries(tpd_bench PUBLIC tpd_mechanics)
