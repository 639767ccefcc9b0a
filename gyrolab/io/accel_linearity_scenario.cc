// Linearity and centrifuge scenarios of an accelerometer (accel_linearity_scenario.h).
#include "gyrolab/io/accel_linearity_scenario.h"

#include <cmath>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/io/accel_dividing_head.h"
#include "gyrolab/io/scenario_sections.h"
#include "gyrolab/io/toml_reader.h"

namespace gyrolab::io {
namespace u = gyrolab::units;
namespace {

constexpr double kPi = 3.14159265358979323846;

// [test] keys shared by both tests: settle_s, record_s, sample_rate_hz, batches.
void ReadTiming(TomlTableReader& test, double& settle_s, double& record_s, double& rate_hz,
                int& batches) {
  if (auto v = test.Number("settle_s")) settle_s = *v;
  if (auto v = test.Number("record_s")) record_s = *v;
  if (auto v = test.Number("sample_rate_hz")) rate_hz = *v;
  if (auto v = test.Integer("batches")) {
    if (*v < 2 || *v > 1000) test.Fail("batches", "must be 2 to 1000");
    batches = static_cast<int>(*v);
  }
  // Each batch needs at least two samples.
  if (record_s * rate_hz < 2.0 * batches) {
    test.Fail("record_s", "gives fewer than 2 samples per batch: raise record_s or lower batches");
  }
}

template <class Options>
void Validate(TomlTableReader& test, const Options& options) {
  try {
    options.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(test.Where("") + "[test]: " + e.what());
  }
}

}  // namespace

AccelLinearityScenario DefaultAccelLinearityScenario() {
  AccelLinearityScenario s;
  s.site = earth::Site::AtDegrees(40.88, -74.26, 100.0);
  s.simulator.step_ns = 1'000'000;  // rung 1 has no dynamics: 1 ms steps
  s.test.settle_s = 1.0;
  s.test.record_s = 10.0;
  return s;
}

AccelLinearityScenario ParseAccelLinearityScenario(std::string_view text,
                                                   const std::string& source) {
  const toml::table root = ParseToml(text, source);
  AccelLinearityScenario s = DefaultAccelLinearityScenario();
  TomlTableReader top(&root, "", source);
  ScenarioHeader header{s.name, s.procedure, s.seed};
  ReadScenarioHeader(top.Table("scenario"), s.procedure, header);
  s.name = header.name;
  s.seed = header.seed;
  ReadSite(top.Table("site"), s.site);
  ReadAccelerometer(top.Table("accelerometer"), s.accelerometer);
  // The rung-3 loop (500 Hz) needs 10 µs RK4 steps; rung 1 has no dynamics. [simulation]
  // step_us overrides either.
  s.simulator.step_ns = s.accelerometer.rung == 3 ? 10'000 : 1'000'000;

  ReadAccelDividingHead(top.Table("dividing_head"), s.head, s.tilt_about_pa);

  TomlTableReader test = top.Table("test");
  if (test.present()) {
    if (auto step = test.Number("step_deg")) {
      // The reduction needs the cardinal angles 0, 90, 180, 270°: the step must divide 90°.
      const double n = 90.0 / *step;
      if (!(*step > 0 && *step <= 90) || std::fabs(n - std::round(n)) > 1e-9) {
        test.Fail("step_deg", "must divide 90 deg (e.g. 5, 10, 15, 30, 45, 90)");
      }
      s.test.angles_rad.clear();
      const int count = static_cast<int>(std::round(4 * n));
      for (int k = 0; k < count; ++k) s.test.angles_rad.push_back(k * 2 * kPi / count);
    }
    ReadTiming(test, s.test.settle_s, s.test.record_s, s.test.sample_rate_hz, s.batches);
    Validate(test, s.test);
    test.Finish();
  }
  ReadSimulator(top.Table("simulation"), s.simulator);
  top.Finish();
  return s;
}

}  // namespace gyrolab::io
