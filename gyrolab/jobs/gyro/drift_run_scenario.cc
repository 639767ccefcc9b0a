#include "gyrolab/jobs/gyro/drift_run_scenario.h"

#include <cmath>

#include "gyrolab/core/units.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

// A stand direction by name in NED.
Eigen::Vector3d Direction(scenario::TomlTableReader& t, const std::string& key,
                          const Eigen::Vector3d& dflt) {
  const auto v = t.String(key);
  if (!v) return dflt;
  if (*v == "north") return Eigen::Vector3d::UnitX();
  if (*v == "south") return -Eigen::Vector3d::UnitX();
  if (*v == "east") return Eigen::Vector3d::UnitY();
  if (*v == "west") return -Eigen::Vector3d::UnitY();
  if (*v == "down") return Eigen::Vector3d::UnitZ();
  if (*v == "up") return -Eigen::Vector3d::UnitZ();
  t.Fail(key, "'" + *v + "' is not a direction: use north, south, east, west, up or down");
}

}  // namespace

DriftRunScenario DefaultDriftRunScenario() {
  DriftRunScenario s;
  s.gyro = instruments::NavigationGradeFloatedGyro();
  s.gyro.turn_on_bias_sigma = (0.003 * u::deg_per_h).si();
  s.site = scenario::LabSite();
  return s;
}

DriftRunScenario ParseDriftRunScenario(std::string_view text, const std::string& source) {
  return ParseDriftRunScenario(scenario::ParseScenarioDocument(text, source));
}

DriftRunScenario ParseDriftRunScenario(const scenario::ScenarioDocument& doc) {
  DriftRunScenario s = DefaultDriftRunScenario();
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, "drift-run", s.name, s.seed, s.site);
  scenario::ReadGyro(top.Table("gyro"), s.gyro);
  scenario::TomlTableReader d = top.Table("drift_run");
  if (d.present()) {
    s.ia_n = Direction(d, "ia", s.ia_n);
    s.oa_n = Direction(d, "oa", s.oa_n);
    if (std::fabs(s.ia_n.dot(s.oa_n)) > 0.5) d.Fail("oa", "must be perpendicular to ia");
    if (auto v = d.Integer("runs", s.runs)) {
      if (*v < 1 || *v > 100) d.Fail("runs", "must be 1 to 100");
      s.runs = static_cast<int>(*v);
    }
    scenario::ReadSi(d, "run_h", u::hour, s.run_s, scenario::Rule::kPositive);
    if (s.run_s > 48 * 3600.0) d.Fail("run_h", "must be at most 48 h");
    if (auto v = d.Number("sample_rate_hz", s.sample_rate_hz)) {
      if (!(*v > 0 && *v <= 1000)) d.Fail("sample_rate_hz", "must be > 0 and <= 1000 Hz");
      s.sample_rate_hz = *v;
    }
    scenario::ReadSi(d, "restart_interval_h", u::hour, s.restart_interval_s,
                     scenario::Rule::kPositive);
    if (s.restart_interval_s < s.run_s) d.Fail("restart_interval_h", "must be >= run_h");
    scenario::ReadSi(d, "averaging_s", u::s, s.averaging_s, scenario::Rule::kPositive);
    if (s.averaging_s * 2 > s.run_s) d.Fail("averaging_s", "must be at most half of run_h");
    if (s.averaging_s * s.sample_rate_hz < 1)
      d.Fail("averaging_s", "must hold at least one sample");
    if (auto v = d.Boolean("fit_noise", s.fit_noise)) s.fit_noise = *v;
    if (auto v = d.Boolean("keep_record", s.keep_record)) s.keep_record = *v;
    d.Finish();
  }
  top.Finish();
  return s;
}

}  // namespace gyrolab::jobs
