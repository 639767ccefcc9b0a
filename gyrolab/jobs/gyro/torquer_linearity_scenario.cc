#include "gyrolab/jobs/gyro/torquer_linearity_scenario.h"

#include <cmath>
#include <limits>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/records/servo_positions.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {

namespace u = gyrolab::units;

TorquerLinearityScenario DefaultTorquerLinearityScenario() {
  TorquerLinearityScenario s;
  s.gyro = instruments::NavigationGradeFloatedGyro();
  s.gyro.torquer_cubic_nonlinearity = 0.02;
  s.site = scenario::LabSite();
  s.table_errors.site = s.site;
  s.table_errors.rate_gain = 1.0;  // replaced by the tuning
  s.procedure = procedures::DefaultTorquerLinearityOptions();
  s.procedure.null_current_A = std::numeric_limits<double>::quiet_NaN();
  s.procedure.settle_s = 20.0;
  s.procedure.record_s = 30.0;
  s.simulator.step_ns = 1'000'000;
  return s;
}

TorquerLinearityScenario ParseTorquerLinearityScenario(std::string_view text,
                                                       const std::string& source) {
  return ParseTorquerLinearityScenario(scenario::ParseScenarioDocument(text, source));
}

TorquerLinearityScenario ParseTorquerLinearityScenario(const scenario::ScenarioDocument& doc) {
  TorquerLinearityScenario s = DefaultTorquerLinearityScenario();
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, std::string(kTorquerLinearityProcedure), s.name, s.seed,
                               s.site);
  s.table_errors.site = s.site;
  scenario::ReadGyro(top.Table("gyro"), s.gyro);
  scenario::TomlTableReader table = top.Table("servo_table");
  if (table.present()) {
    scenario::ReadSi(table, "bandwidth_hz", u::Hz, s.servo_bandwidth_hz, scenario::Rule::kPositive);
    scenario::ReadSi(table, "encoder_resolution_arcsec", u::arcsec,
                     s.table_errors.encoder_resolution, scenario::Rule::kNonNegative);
    table.Finish();
  }
  scenario::TomlTableReader procedure = top.Table("procedure");
  if (procedure.present()) {
    if (auto v = procedure.Integer("position", s.position)) {
      if (*v < 1 || *v > 6) procedure.Fail("position", "must be a servo position 1-6");
      s.position = static_cast<int>(*v);
    }
    scenario::ReadSi(procedure, "null_current_mA", u::mA, s.procedure.null_current_A);
    // Steps Δ_k = first·ratio^k, k = 0 .. count−1.
    double first = s.procedure.steps_A.front();
    double ratio = 2.0;
    auto count = static_cast<std::int64_t>(s.procedure.steps_A.size());
    scenario::ReadSi(procedure, "first_step_mA", u::mA, first, scenario::Rule::kPositive);
    if (auto v = procedure.Number("step_ratio", ratio)) {
      if (!(*v > 1)) procedure.Fail("step_ratio", "must be > 1");
      ratio = *v;
    }
    if (auto v = procedure.Integer("step_count", count)) {
      if (*v < 2 || *v > 20) procedure.Fail("step_count", "must be 2-20");
      count = *v;
    }
    s.procedure.steps_A.clear();
    for (std::int64_t k = 0; k < count; ++k) {
      s.procedure.steps_A.push_back(first * std::pow(ratio, static_cast<double>(k)));
    }
    scenario::ReadSi(procedure, "settle_s", u::s, s.procedure.settle_s, scenario::Rule::kPositive);
    scenario::ReadSi(procedure, "record_s", u::s, s.procedure.record_s, scenario::Rule::kPositive);
    scenario::ReadSi(procedure, "sample_rate_hz", u::Hz, s.procedure.sample_rate_hz,
                     scenario::Rule::kPositive);
    procedure.Finish();
  }
  s.procedure.orientation = records::ServoPositionOrientation(s.position);
  scenario::ReadSimulator(top.Table("simulation"), s.simulator);
  top.Finish();
  return s;
}

}  // namespace gyrolab::jobs
