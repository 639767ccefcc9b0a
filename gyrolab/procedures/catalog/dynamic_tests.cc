#include "gyrolab/procedures/catalog/dynamic_tests.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "gyrolab/core/contracts.h"

namespace gyrolab::procedures {
namespace {

void RequirePositive(double v, const char* what) {
  Require(std::isfinite(v) && v > 0, what, "must be finite and > 0");
}

// A whole number of samples at `rate_hz` covering at least `seconds`.
double WholeSamples(double seconds, double rate_hz) {
  return std::ceil(seconds * rate_hz - 1e-9) / rate_hz;
}

}  // namespace

void FrequencyResponseTestOptions::Validate() const {
  Require(frequencies_hz.size() >= 3, "frequency-response test frequencies",
          "needs at least 3 frequencies");
  for (double f : frequencies_hz) {
    RequirePositive(f, "frequency-response test frequency (Hz)");
    Require(sample_rate_hz >= 10.0 * f, "frequency-response test sample rate",
            fmt::format("must be at least 10 samples per cycle of {} Hz", f));
  }
  RequirePositive(rate_amplitude, "frequency-response test rate amplitude");
  RequirePositive(settle_s, "frequency-response test settle time");
  RequirePositive(record_cycles, "frequency-response test record cycles");
  Require(record_cycles >= 2, "frequency-response test record cycles", "must be >= 2");
  RequirePositive(min_record_s, "frequency-response test minimum record time");
  RequirePositive(sample_rate_hz, "frequency-response test sample rate");
}

Procedure FrequencyResponseTest(const FrequencyResponseTestOptions& options) {
  options.Validate();
  Procedure p{"frequency-response", {}};
  int k = 0;
  for (double f : options.frequencies_hz) {
    ++k;
    const std::string label = fmt::format("{:g} Hz", f);
    const double amplitude = options.rate_amplitude / (2.0 * std::numbers::pi * f);
    p.steps.push_back({label + " amplitude", k, Command{"amplitude", {amplitude}}});
    p.steps.push_back({label + " frequency", k, Command{"frequency", {f}}});
    p.steps.push_back({label + " settle", k, Dwell{options.settle_s}});
    const double record = WholeSamples(std::max(options.record_cycles / f, options.min_record_s),
                                       options.sample_rate_hz);
    p.steps.push_back({label, k, Record{record, 1.0 / options.sample_rate_hz}});
  }
  p.Validate();
  return p;
}

void StepResponseTestOptions::Validate() const {
  Require(std::isfinite(rate_step) && rate_step != 0, "step-response test rate step",
          "must be finite and non-zero");
  RequirePositive(settle_s, "step-response test settle time");
  RequirePositive(baseline_s, "step-response test baseline time");
  RequirePositive(record_s, "step-response test record time");
  RequirePositive(sample_rate_hz, "step-response test sample rate");
  Require(baseline_s * sample_rate_hz >= 5, "step-response test baseline",
          "must hold at least 5 samples");
}

Procedure StepResponseTest(const StepResponseTestOptions& options) {
  options.Validate();
  const double dt = 1.0 / options.sample_rate_hz;
  Procedure p{"step-response", {}};
  p.steps.push_back({"table at rest", 1, Command{"rate", {0.0}}});
  p.steps.push_back({"settle", 1, Dwell{options.settle_s}});
  p.steps.push_back(
      {"baseline", 1, Record{WholeSamples(options.baseline_s, options.sample_rate_hz), dt}});
  p.steps.push_back({"rate step", 2, Command{"rate", {options.rate_step}}});
  p.steps.push_back(
      {"response", 2, Record{WholeSamples(options.record_s, options.sample_rate_hz), dt}});
  p.Validate();
  return p;
}

}  // namespace gyrolab::procedures
