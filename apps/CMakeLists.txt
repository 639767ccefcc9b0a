add_executable(gyrolab gyrolab/main.cc gyrolab/command_run.cc gyrolab/command_reduce.cc
  gyrolab/command_reduce_servo_test.cc
  gyrolab/command_reduce_accel_tilt.cc
  gyrolab/command_earth.cc gyrolab/command_drift.cc gyrolab/command_psd.cc gyrolab/command_allan.cc
  gyrolab/command_simulate_noise.cc
  gyrolab/command_reduce_tumble.cc
  gyrolab/command_reduce_rate_table.cc
  gyrolab/command_reduce_drift_run.cc
  gyrolab/command_reduce_dynamic.cc
  gyrolab/command_reduce_accel_linearity.cc
  gyrolab/command_reduce_rate_switch.cc
  gyrolab/command_reduce_vibration.cc
  gyrolab/command_reduce_accel_sled.cc
  gyrolab/command_reduce_accel_vibration.cc
  gyrolab/command_reduce_accel_counts.cc
  gyrolab/command_reduce_accel_shaker.cc
  gyrolab/command_reduce_accel_transient.cc
  gyrolab/series_options.cc gyrolab/output.cc
)
target_compile_options(gyrolab PRIVATE ${GYROLAB_WARNINGS})
# Every command file includes CLI11 (header-only, ~20 s per file at -O3): two batches of 12
# parse it and emit its inline functions twice instead of 24 times, and keep both cores busy.
set_target_properties(gyrolab PROPERTIES UNITY_BUILD ${GYROLAB_UNITY_BUILD}
                                         UNITY_BUILD_BATCH_SIZE 12)
target_link_libraries(gyrolab PRIVATE gyrolab::jobs CLI11::CLI11 fmt::fmt)
set_target_properties(gyrolab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
