# Google Benchmark programs for the hot paths. Build: cmake --preset bench && cmake --build
# --preset bench; run: build/release/bench/gyrolab_bench
add_executable(gyrolab_bench gyro_simulation_bench.cc six_position_job_bench.cc parse_bench.cc
  allan_bench.cc
  stream_bench.cc
  tumble_bench.cc
  rate_table_bench.cc
  drift_run_bench.cc
  frequency_response_bench.cc
  servo_test_bench.cc
  accel_tilt_bench.cc
  sled_bench.cc
  accel_instruments_bench.cc
  drift_stream_bench.cc
  accel_vibration_bench.cc
  accel_counting_bench.cc
  accel_frequency_response_bench.cc
  accel_transient_bench.cc
)
target_compile_options(gyrolab_bench PRIVATE ${GYROLAB_WARNINGS})
target_link_libraries(gyrolab_bench PRIVATE gyrolab::jobs benchmark::benchmark_main)
