#pragma once
// Shared pieces of the libFuzzer targets (docs/reference/sanitizers-and-fuzzing.md).
//
// A parser of outside input may reject its input only with one of gyrolab's documented input
// errors (core/error.h: InputError, ConfigError, ParameterError). Anything else is a finding:
// a crash or a sanitizer report, another exception escaping (libFuzzer reports it as a
// deadly signal), or a value the parser promises never to return (a NaN it claims to reject),
// reported through FuzzFinding, which aborts with the reason.
#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <string_view>

#include "gyrolab/core/error.h"

namespace gyrolab::fuzz {

// The input bytes as text.
inline std::string_view AsText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Stops the run with `what`: libFuzzer then saves the input as crash-<hash>.
[[noreturn]] inline void FuzzFinding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

// Runs `parse()`; the documented rejections return false, a result returns true.
template <class F>
bool AcceptsOrRejects(F&& parse) {
  try {
    parse();
    return true;
  } catch (const InputError&) {
  } catch (const ConfigError&) {
  } catch (const ParameterError&) {
  }
  return false;
}

// Every value finite, or a finding naming `what` and the index.
inline void RequireFinite(std::span<const double> values, const std::string& what) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      FuzzFinding(what + "[" + std::to_string(i) + "] = " + std::to_string(values[i]) +
                  " was accepted by a parser that rejects non-finite values");
    }
  }
}

// One scratch file per process, rewritten with each input: for the readers that take a path
// (raw series, HDF5). Unlinked at exit.
class ScratchInputFile {
 public:
  explicit ScratchInputFile(const char* suffix) {
    const char* dir = std::getenv("TMPDIR");
    path_ = std::string(dir != nullptr && *dir != '\0' ? dir : "/tmp") + "/gyrolab-fuzz-" +
            std::to_string(getpid()) + suffix;
  }
  ~ScratchInputFile() { unlink(path_.c_str()); }
  ScratchInputFile(const ScratchInputFile&) = delete;
  ScratchInputFile& operator=(const ScratchInputFile&) = delete;

  // Replaces the file's contents by the bytes; returns its path.
  const std::string& Write(const std::uint8_t* data, std::size_t size) {
    const int fd = open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fd < 0) FuzzFinding("cannot write the scratch file " + path_);
    std::size_t done = 0;
    while (done < size) {
      const ssize_t n = write(fd, data + done, size - done);
      if (n <= 0) FuzzFinding("cannot write the scratch file " + path_);
      done += static_cast<std::size_t>(n);
    }
    close(fd);
    return path_;
  }

 private:
  std::string path_;
};

}  // namespace gyrolab::fuzz
