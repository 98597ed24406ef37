add_library(tpd_app run_command.cpp check_command.cpp run_checkpoint.cpp run_frames.cpp run_ranks.cpp interrupt_handler.cpp run_recorder.cpp run_summary.cpp analyze_command.cpp bed_study_output.cpp fit_command.cpp run_comparison.cpp study_command.cpp study_tables.cpp version.cpp)
# tpd study draws its figure with scripts/plot_study.py from the source tree.
target_compile_definitions(tpd_app PRIVATE TPD_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
target_link_libraries(tpd_app PUBLIC tpd_coupling tpd_analysis PRIVATE CLI11::CLI11)
add_executable(tpd main.cpp)
target_link_libraries(tpd PRIVATE tpd_app tpd_bench CLI11::CLI11)

# tpd --version: the commit, read at every build (cmake/git_commit.cmake rewrites the header only when it
# changes), the version and the build type.
add_custom_target(tpd_git_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/app/git_commit.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/app/git_commit.hpp
  COMMENT "tpd: reading the git commit")
add_dependencies(tpd_app tpd_git_commit)
target_include_directories(tpd_app PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS
  "TPD_VERSION=\"${PROJECT_VERSION}\";TPD_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\"")
