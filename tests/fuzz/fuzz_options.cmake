# GYROLAB_FUZZ=ON (docs/reference/sanitizers-and-fuzzing.md): the whole tree instrumented for libFuzzer
# coverage, AddressSanitizer and UndefinedBehaviorSanitizer; the targets of tests/fuzz link
# libFuzzer. Included from the top-level CMakeLists.txt before the modules, so that every
# library gets the flags.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "GYROLAB_FUZZ needs clang (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14, or "
                      "`cmake --preset fuzz`")
endif()
if(GYROLAB_SANITIZE)
  message(FATAL_ERROR "GYROLAB_FUZZ already builds with ASan and UBSan; leave GYROLAB_SANITIZE OFF")
endif()
# Coverage instrumentation without libFuzzer's main (the libraries), the sanitizers everywhere;
# UBSan findings abort, so that libFuzzer keeps the input.
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                    -fno-sanitize-recover=all)
add_link_options(-fsanitize=address,undefined)
# The GCC builds are the warnings gate. clang's own diagnostics (its -Wconversion includes
# -Wsign-conversion, it does not know `#pragma GCC ivdep`) do not stop the fuzz build.
list(APPEND GYROLAB_WARNINGS -Wno-error -Wno-sign-conversion -Wno-unknown-pragmas)
# Only the libraries and the fuzz targets: no test suite, no benchmarks.
set(GYROLAB_BUILD_TESTS OFF)
set(GYROLAB_BUILD_BENCH OFF)
