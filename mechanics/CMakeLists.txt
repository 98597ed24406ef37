add_library(tpd_mechanics
  material.cpp particles.cpp contact_law.cpp neighbor_list.cpp wall_neighbors.cpp contact_forces.cpp
  verlet_stepper.cpp mechanics_system.cpp observables.cpp contact_graph.cpp packing.cpp equilibrium.cpp contact_stiffness.cpp
  relaxation.cpp damped_relaxation.cpp fire_relaxation.cpp density_scaling.cpp newton_relaxation.cpp random_insertion.cpp
  rough_wall.cpp contact_batch.cpp pair_constants.cpp spatial_sort.cpp grain_ids.cpp rest_forces.cpp contact_report.cpp
  bisection.cpp domain_mechanics.cpp domain_gather.cpp domain_relaxation.cpp stage_decomposition.cpp domain_springs.cpp
  radius_ramp.cpp)
target_include_directories(tpd_mechanics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tpd_mechanics PUBLIC tpd_numerics OpenMP::OpenMP_CXX)
