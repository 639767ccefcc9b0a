# Integration tests: round trips across layers (scenario → simulation → record → reduction).
add_executable(gyrolab_integration_test integration/six_position_round_trip_test.cc
                                        integration/drift_faults_test.cc)
target_compile_options(gyrolab_integration_test PRIVATE ${GYROLAB_WARNINGS})
gyrolab_test_build_settings(gyrolab_integration_test)
target_link_libraries(gyrolab_integration_test PRIVATE gyrolab::jobs GTest::gtest_main)
gtest_discover_tests(gyrolab_integration_test DISCOVERY_TIMEOUT 60)

# Command-line behaviour: exit codes, messages, no partial output files.
add_test(NAME cli.bad_input_and_outputs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:gyrolab>
          ${PROJECT_SOURCE_DIR})
# The include layering of ../shared/design/architecture.md.
add_test(NAME layering.includes_point_down
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/check_layering.py ${PROJECT_SOURCE_DIR})
# No hand-written unit conversion (π, 180/π, π/180) outside gyrolab/core (tools/check_units.py).
add_test(NAME units.no_hand_conversions
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/check_units.py ${PROJECT_SOURCE_DIR})
# Sources follow the repository's .clang-format (skipped where clang-format is not installed).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME format.clang_format
    COMMAND bash -c "cd '${PROJECT_SOURCE_DIR}' && git ls-files -z -- '*.h' '*.cc' | xargs -0 '${CLANG_FORMAT}' --dry-run --Werror"
  )
endif()
