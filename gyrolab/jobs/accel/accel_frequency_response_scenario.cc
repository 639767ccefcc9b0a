// The shaker scenarios of an accelerometer (accel_frequency_response_scenario.h).
#include "gyrolab/jobs/accel/accel_frequency_response_scenario.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/accel/captured_pendulous_accel.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {
namespace u = gyrolab::units;
namespace {

bool Whole(double x) { return std::fabs(x - std::round(x)) < 1e-6 * std::max(1.0, x); }

// A strictly increasing array of positive numbers, or a ConfigError at `key`.
std::vector<double> Increasing(scenario::TomlTableReader& t, const std::string& key,
                               const std::vector<double>& v, std::size_t min_size) {
  if (v.size() < min_size) t.Fail(key, fmt::format("needs {} or more values", min_size));
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!(v[k] > 0)) t.Fail(key, "each value must be > 0");
    if (k > 0 && !(v[k] > v[k - 1])) {
      t.Fail(key, fmt::format("must increase strictly ({:g} follows {:g})", v[k], v[k - 1]));
    }
  }
  return v;
}

}  // namespace

AccelShakerScenario DefaultAccelShakerScenario(std::string_view procedure) {
  AccelShakerScenario s;
  s.procedure = std::string(procedure);
  s.site = scenario::LabSite();
  s.accelerometer.rung = 3;
  s.simulator.step_ns = 10'000;  // the 500 Hz loop with 5 kHz stop contact: RK4 at 10 µs
  if (s.capture_limits()) {
    s.name = "capture limits of an inertial-grade accelerometer";
    s.frequencies_hz = {20.0, 200.0, 500.0};
    for (double g = 10.0; g <= 40.0; g += 2.0) s.amplitudes.push_back((g * u::g0).si());
  } else {
    s.name = "frequency response of an inertial-grade accelerometer";
    s.frequencies_hz = {20, 50, 100, 200, 300, 400, 500, 600, 800, 1000, 1500, 2000};
    s.amplitude = u::g0.si();
  }
  return s;
}

AccelShakerScenario ParseAccelShakerScenario(std::string_view text, const std::string& source,
                                             std::string_view procedure) {
  return ParseAccelShakerScenario(scenario::ParseScenarioDocument(text, source), procedure);
}

AccelShakerScenario ParseAccelShakerScenario(const scenario::ScenarioDocument& doc,
                                             std::string_view procedure) {
  AccelShakerScenario s = DefaultAccelShakerScenario(procedure);
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, s.procedure, s.name, s.seed, s.site);
  scenario::TomlTableReader accel = top.Table("accelerometer");
  scenario::ReadAccelerometer(accel, s.accelerometer);
  if (s.accelerometer.rung != 3) {
    accel.Fail("rung",
               "must be 3 for the shaker tests: the captured pendulous loop (rung 1 has no "
               "dynamics, so no frequency response and no capture limits)");
  }
  scenario::TomlTableReader test = top.Table("test");
  if (test.present()) {
    if (auto v = test.NumberArray("frequencies_hz")) {
      s.frequencies_hz = Increasing(test, "frequencies_hz", *v, s.capture_limits() ? 1 : 3);
    }
    if (s.capture_limits()) {
      if (auto v = test.NumberArray("amplitudes_g")) {
        s.amplitudes.clear();
        for (double g : Increasing(test, "amplitudes_g", *v, 2)) {
          s.amplitudes.push_back((g * u::g0).si());
        }
      }
    } else {
      scenario::ReadSi(test, "amplitude_g", u::g0, s.amplitude, scenario::Rule::kPositive);
    }
    scenario::ReadSi(test, "settle_s", u::s, s.test.settle_s, scenario::Rule::kPositive);
    scenario::ReadSi(test, "record_s", u::s, s.test.record_s, scenario::Rule::kPositive);
    scenario::ReadSi(test, "sample_rate_hz", u::Hz, s.test.sample_rate_hz,
                     scenario::Rule::kPositive);
    test.Finish();
  }
  // Whole periods of every frequency, and the sampling above 4 f.
  for (double f : s.frequencies_hz) {
    if (!Whole(s.test.record_s * f)) {
      test.Fail("record_s", fmt::format("{:g} s is not a whole number of periods of {:g} Hz: "
                                        "choose record_s so that record_s × f is an integer",
                                        s.test.record_s, f));
    }
  }
  if (!(s.test.sample_rate_hz > 4.0 * s.frequencies_hz.back())) {
    test.Fail("sample_rate_hz", fmt::format("must exceed 4 × the highest frequency ({:g} Hz)",
                                            s.frequencies_hz.back()));
  }
  if (!Whole(s.test.record_s * s.test.sample_rate_hz)) {
    test.Fail("record_s", "must be a whole number of sample periods");
  }
  const auto& p = s.accelerometer.parameters;
  if (!s.capture_limits()) {
    // A frequency response is linear only below the amplifier limit.
    const TransferFunction t = instruments::CapturedLoopTransferFunction(p);
    for (double f : s.frequencies_hz) {
      const double peak = s.amplitude * std::abs(t.Evaluate({0.0, 2.0 * std::numbers::pi * f}));
      if (peak >= p.CurrentCapacity()) {
        test.Fail("amplitude_g",
                  fmt::format("{:g} g drives the current to {:.4g} mA at {:g} Hz, beyond the "
                              "{:.4g} mA amplifier limit: lower amplitude_g (the capture-limits "
                              "test is procedure \"accel-capture-limits\")",
                              s.amplitude / u::g0.si(), peak * 1e3, f, p.CurrentCapacity() * 1e3));
      }
    }
    s.test.dwells = procedures::FrequencyResponseDwells(s.frequencies_hz, s.amplitude);
  } else {
    if (!std::isfinite(p.CurrentCapacity())) {
      accel.Fail("current_limit_mA",
                 "the capture-limits test needs an amplifier current limit (> 0)");
    }
    s.test.dwells = procedures::CaptureLimitDwells(s.frequencies_hz, s.amplitudes);
  }
  scenario::ReadSimulator(top.Table("simulation"), s.simulator);
  top.Finish();
  return s;
}

}  // namespace gyrolab::jobs
