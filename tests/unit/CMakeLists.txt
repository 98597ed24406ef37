# Unit tests: one executable per module concern; all run under the sanitizer build too (label sanitize).
function(tpd_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE tpd_app tpd_coupling GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE TPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${ARGN}")
endfunction()

tpd_test(test_hertz_collision sanitize)
