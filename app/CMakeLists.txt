add_library(tpd_app run_command.cpp analyze_command.cpp bed_study_output.cpp fit_command.cpp)
target_link_libraries(tpd_app PUBLIC tpd_coupling tpd_analysis)
add_executable(tpd main.cpp)
target_link_libraries(tpd PRIVATE tpd_app tpd_bench CLI11::CLI11)
