# libFuzzer targets, one per parser of outside input (docs/reference/sanitizers-and-fuzzing.md). Configured
# only with GYROLAB_FUZZ=ON (clang; see fuzz_options.cmake). Target <name> is <name>_fuzz.cc,
# built as bin/fuzz/fuzz_<name>, with its seed corpus in corpus/<name>/; scripts/fuzz.sh runs
# every target listed in fuzz_targets.txt (written here).

set(GYROLAB_FUZZ_TARGETS "")

# gyrolab_fuzz_target(<name> <gyrolab modules>)
function(gyrolab_fuzz_target name)
  set(target fuzz_${name})
  add_executable(${target} ${name}_fuzz.cc)
  target_compile_options(${target} PRIVATE ${GYROLAB_WARNINGS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  foreach(module IN LISTS ARGN)
    target_link_libraries(${target} PRIVATE gyrolab::${module})
  endforeach()
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/fuzz)
  set(GYROLAB_FUZZ_TARGETS ${GYROLAB_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

# One line per target.
gyrolab_fuzz_target(scenario_toml jobs)
gyrolab_fuzz_target(record_csv records)
gyrolab_fuzz_target(series_text io)
gyrolab_fuzz_target(series_raw io)
gyrolab_fuzz_target(series_hdf5 io)
gyrolab_fuzz_target(sled_record reduction)
# The `--set KEY=VALUE` overrides (scenario/overrides.h, ApplySetOverride) join after the
# jobtype branch lands: add set_override_fuzz.cc and the line
#   gyrolab_fuzz_target(set_override scenario)

add_custom_target(gyrolab_fuzz_targets)
foreach(name IN LISTS GYROLAB_FUZZ_TARGETS)
  add_dependencies(gyrolab_fuzz_targets fuzz_${name})
endforeach()
list(JOIN GYROLAB_FUZZ_TARGETS "\n" fuzz_target_lines)
file(WRITE ${CMAKE_BINARY_DIR}/fuzz_targets.txt "${fuzz_target_lines}\n")

# The generator of corpus/series_hdf5 (not a fuzz target).
add_executable(make_hdf5_seeds make_hdf5_seeds.cc)
target_compile_options(make_hdf5_seeds PRIVATE ${GYROLAB_WARNINGS})
target_link_libraries(make_hdf5_seeds PRIVATE hdf5::hdf5)
set_target_properties(make_hdf5_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/fuzz)
