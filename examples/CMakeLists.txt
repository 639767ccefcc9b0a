# Small programs showing the library API; compiled in CI (and run by ctest).
add_executable(example_six_position_rate six_position_rate.cc)
target_compile_options(example_six_position_rate PRIVATE ${GYROLAB_WARNINGS})
target_link_libraries(example_six_position_rate PRIVATE gyrolab::jobs)
if(GYROLAB_BUILD_TESTS)
  add_test(NAME example.six_position_rate COMMAND example_six_position_rate)
endif()
