add_library(tpd_app run_command.cpp interrupt_handler.cpp run_recorder.cpp run_summary.cpp analyze_command.cpp bed_study_output.cpp fit_command.cpp run_comparison.cpp study_command.cpp study_tables.cpp)
# tpd study draws its figure with scripts/plot_study.py from the source tree.
target_compile_definitions(tpd_app PRIVATE TPD_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
target_link_libraries(tpd_app PUBLIC tpd_coupling tpd_analysis)
add_executable(tpd main.cpp)
target_link_libraries(tpd PRIVATE tpd_app tpd_bench CLI11::CLI11)
