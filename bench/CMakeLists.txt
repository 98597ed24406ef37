add_library(tpd_bench settled_bed.cpp tiled_bed.cpp mechanics_bench.cpp thermal_bench.cpp bed_heat.cpp heat_ranks_bench.cpp
  mechanics_ranks_bench.cpp output_ranks_bench.cpp)
target_link_libraries(tpd_bench PUBLIC tpd_coupling tpd_mechanics tpd_thermal)
