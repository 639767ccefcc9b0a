# gyrolab_test_build_settings(<target>): how a test program is compiled. In optimised builds
# its files are compiled at GYROLAB_TEST_OPTIMIZE (-O1 by default) instead of -O3: the tests
# spend their time in the library, which keeps the build's level. x86-64 without -mfma gives
# the same IEEE results at every -O level (no -ffast-math, no contraction), so no figure
# depends on it. Test files are not batched (UNITY_BUILD): many define the same file-local
# helpers (kG, Shipped(), Find(), ...), which a batch would have to rename first.
function(gyrolab_test_build_settings target)
  if(GYROLAB_TEST_OPTIMIZE)
    target_compile_options(${target} PRIVATE
      $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:${GYROLAB_TEST_OPTIMIZE}>)
  endif()
endfunction()

# gyrolab_module(NAME <name> DEPS <gyrolab modules> EXTERNAL <targets> SYSTEM_INCLUDES <dirs>
#                TEST_DEPS <gyrolab modules the unit tests use besides the module>)
# One static library per folder gyrolab/<name>: every .cc file directly in the folder and in
# its sub-folders except test/ directories. Unit tests in any test/*_test.cc below it become one GoogleTest
# program gyrolab_<name>_test registered with ctest.
function(gyrolab_module)
  cmake_parse_arguments(M "" "NAME" "DEPS;EXTERNAL;SYSTEM_INCLUDES;TEST_DEPS" ${ARGN})
  set(dir ${CMAKE_CURRENT_SOURCE_DIR})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*.cc)
  list(FILTER sources EXCLUDE REGEX "/test/")
  set(target gyrolab_${M_NAME})
  if(sources)
    add_library(${target} STATIC ${sources})
    set(scope PUBLIC)
  else()
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  endif()
  add_library(gyrolab::${M_NAME} ALIAS ${target})
  target_include_directories(${target} ${scope} ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
  if(sources)
    target_compile_options(${target} PRIVATE ${GYROLAB_WARNINGS})
    # One translation unit per batch of a module's files (GYROLAB_UNITY_BUILD): the heavy
    # headers (Eigen, fmt, toml++, nlohmann/json) are parsed once per batch, not once per file.
    set_target_properties(${target} PROPERTIES UNITY_BUILD ${GYROLAB_UNITY_BUILD}
                                               UNITY_BUILD_BATCH_SIZE ${GYROLAB_UNITY_BATCH})
  endif()
  foreach(dep IN LISTS M_DEPS)
    target_link_libraries(${target} ${scope} gyrolab::${dep})
  endforeach()
  target_link_libraries(${target} ${scope} ${M_EXTERNAL})
  if(M_SYSTEM_INCLUDES)
    target_include_directories(${target} SYSTEM ${scope} ${M_SYSTEM_INCLUDES})
  endif()

  if(GYROLAB_BUILD_TESTS)
    file(GLOB_RECURSE tests CONFIGURE_DEPENDS ${dir}/*_test.cc)
    list(FILTER tests INCLUDE REGEX "/test/[^/]*_test\\.cc$")
    if(tests)
      add_executable(${target}_test ${tests})
      target_compile_options(${target}_test PRIVATE ${GYROLAB_WARNINGS})
      gyrolab_test_build_settings(${target}_test)
      target_link_libraries(${target}_test PRIVATE ${target} GTest::gtest_main GTest::gmock)
      foreach(dep IN LISTS M_TEST_DEPS)
        target_link_libraries(${target}_test PRIVATE gyrolab::${dep})
      endforeach()
      target_compile_definitions(${target}_test PRIVATE
        GYROLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
      gtest_discover_tests(${target}_test DISCOVERY_TIMEOUT 60
        PROPERTIES ENVIRONMENT "GYROLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
    endif()
  endif()
endfunction()
