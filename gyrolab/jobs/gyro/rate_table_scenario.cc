#include "gyrolab/jobs/gyro/rate_table_scenario.h"

#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/rotation.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_rate.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

std::string At(const std::string& source, const toml::node& node) {
  return scenario::Location(&node, source);
}

// Reads and removes the array `key` of numbers from `table` (the strict reader never sees it).
// `located` is the same table in the parsed document (a copy keeps no source lines).
std::optional<std::vector<double>> TakeArray(toml::table* table, const toml::table* located,
                                             const std::string& path, const std::string& key,
                                             const std::string& source) {
  if (!table) return std::nullopt;
  toml::node* node = table->get(key);
  if (!node) return std::nullopt;
  const std::string where = At(source, *located->get(key)) + path + "." + key + ": ";
  const toml::array* array = node->as_array();
  if (!array) throw ConfigError(where + "must be an array of numbers, e.g. [25, 50, 100]");
  std::vector<double> values;
  for (const toml::node& element : *array) {
    std::optional<double> v;
    if (auto f = element.value_exact<double>()) v = *f;
    if (auto i = element.value_exact<std::int64_t>()) v = static_cast<double>(*i);
    if (!v || !std::isfinite(*v) || *v <= 0)
      throw ConfigError(where + "every element must be a finite number > 0");
    values.push_back(*v);
  }
  table->erase(key);
  return values;
}

std::vector<double> ToSi(const std::vector<double>& v, double unit) {
  std::vector<double> out;
  for (double x : v) out.push_back(x * unit);
  return out;
}

double EarthRateAlongIa(const RateTableScenario& s) {
  return earth::EarthRateNed(s.table.site.latitude_rad).dot(s.table.geometry.NominalIaNed());
}

}  // namespace

RateTableScenario DefaultRateTableScenario() {
  RateTableScenario s;
  s.gyro = instruments::NavigationGradeFloatedGyro();
  s.gyro.torquer_cubic_nonlinearity = 0.01;  // 1/A²: ≈ 0.1 % at 333 mA
  s.table.site = scenario::LabSite();
  s.table.rate_scale_error = 100e-6;
  s.table.rate_offset = (0.01 * u::deg_per_h).si();
  s.table.rate_ripple = 100e-6;
  s.table.geometry.wobble_rad = (2.0 * u::arcsec).si();
  s.table.encoder_counts_per_rev = 1 << 20;
  const double dph = u::deg_per_h.si();
  s.procedure.ladder_rates = ToSi({25, 50, 100, 150, 200}, dph);
  s.procedure.threshold_steps = ToSi({0.005, 0.01, 0.02, 0.05, 0.1}, dph);
  s.procedure.resolution_baseline = 100 * dph;
  s.procedure.resolution_steps = ToSi({0.005, 0.01, 0.02, 0.05, 0.1}, dph);
  s.procedure.input_limit_rates = ToSi({210, 220, 230, 240, 250, 260}, dph);
  s.simulator.step_ns = 100'000;
  return s;
}

double CaptureRange(const RateTableScenario& s, int sign) {
  const auto& g = s.gyro;
  if (g.current_limit <= 0) return std::numeric_limits<double>::infinity();
  const double i = g.current_limit;
  const double top = g.RateScaleFactor() * (i + g.torquer_cubic_nonlinearity * i * i * i);
  // Bias at rest with IA along the table axis: earth rate + R + U_s a_i + U_i a_s (+ S a_i a_s).
  const Eigen::Vector3d f_n(0, 0, -s.table.site.LocalGravity());
  const Eigen::Vector3d ia = s.table.geometry.NominalIaNed();
  const Eigen::Vector3d sa = ia.cross(s.table.geometry.NominalOaNed());
  const double ai = f_n.dot(ia), as = f_n.dot(sa);
  const double bias = EarthRateAlongIa(s) + g.fixed_drift - g.mass_unbalance_sa * ai +
                      g.mass_unbalance_ia * as + g.anisoelastic * ai * as;
  return top - sign * bias;
}

void CheckCaptureRange(const RateTableScenario& s) {
  const double top = s.procedure.MaxInRangeRate();
  for (int sign : {+1, -1}) {
    const double range = CaptureRange(s, sign);
    const double reached = std::fabs(s.table.MeanTrueRate(sign * top));
    if (reached > range) {
      throw ParameterError(fmt::format(
          "rate-table test: table rate {}{:.6g} deg/h is outside the gyro's capture range "
          "({}{:.6g} deg/h at the {:.6g} mA current limit, after the earth rate and bias); "
          "lower the ladder, threshold and resolution rates, or test the limit with "
          "input_limit_deg_per_h",
          sign > 0 ? "+" : "-", top / u::deg_per_h.si(), sign > 0 ? "+" : "-",
          range / u::deg_per_h.si(), s.gyro.current_limit / u::mA.si()));
    }
  }
}

RateTableScenario ParseRateTableScenario(std::string_view text, const std::string& source) {
  return ParseRateTableScenario(scenario::ParseScenarioDocument(text, source));
}

RateTableScenario ParseRateTableScenario(const scenario::ScenarioDocument& doc) {
  // A copy: the arrays of [procedure] are taken out of it before the strict reader runs.
  toml::table root = doc.root;
  const std::string& source = doc.source;
  RateTableScenario s = DefaultRateTableScenario();
  // Arrays of the [procedure] table, read before the strict reader sees the table.
  toml::table* procedure_table = root["procedure"].as_table();
  const toml::table* located_procedure = doc.root["procedure"].as_table();
  const double dph = u::deg_per_h.si();
  auto take = [&](const char* key, std::vector<double>& into) {
    if (auto v = TakeArray(procedure_table, located_procedure, "procedure", key, source)) {
      into = ToSi(*v, dph);
    }
  };
  std::string ladder_where = source + ": procedure.ladder_deg_per_h: ";
  if (located_procedure) {
    if (const toml::node* n = located_procedure->get("ladder_deg_per_h"))
      ladder_where = At(source, *n) + "procedure.ladder_deg_per_h: ";
  }
  take("ladder_deg_per_h", s.procedure.ladder_rates);
  take("threshold_steps_deg_per_h", s.procedure.threshold_steps);
  take("resolution_steps_deg_per_h", s.procedure.resolution_steps);
  take("input_limit_deg_per_h", s.procedure.input_limit_rates);

  scenario::TomlTableReader top(&root, "", source);
  scenario::ReadSharedSections(top, "rate-table", s.name, s.seed, s.table.site);

  scenario::TomlTableReader table = top.Table("table");
  if (table.present()) {
    if (auto axis = table.String("axis")) {
      if (*axis == "polar") {
        s.table.geometry.axis_n = lab::PolarAxisNed(s.table.site.latitude_rad);
      } else if (auto d = ParseDirectionNed(*axis)) {
        s.table.geometry.axis_n = *d;
      } else {
        table.Fail("axis", "must be \"polar\" or a direction N, E, S, W, Up, Down");
      }
    }
    if (auto mark = table.String("zero_mark")) {
      if (auto d = ParseDirectionNed(*mark)) {
        s.table.geometry.zero_mark_n = *d;
      } else {
        table.Fail("zero_mark", "must be a direction N, E, S, W, Up, Down");
      }
    }
    double tilt_n = 0, tilt_e = 0;
    scenario::ReadSi(table, "axis_tilt_about_north_arcsec", u::arcsec, tilt_n);
    scenario::ReadSi(table, "axis_tilt_about_east_arcsec", u::arcsec, tilt_e);
    s.table.geometry.alignment_error = Eigen::Vector3d(tilt_n, tilt_e, 0.0);
    scenario::ReadSi(table, "wobble_arcsec", u::arcsec, s.table.geometry.wobble_rad);
    scenario::ReadSi(table, "wobble_phase_deg", u::deg, s.table.geometry.wobble_phase_rad);
    scenario::ReadSi(table, "rate_scale_error_ppm", u::ppm, s.table.rate_scale_error);
    scenario::ReadSi(table, "rate_offset_deg_per_h", u::deg_per_h, s.table.rate_offset);
    scenario::ReadSi(table, "rate_ripple_ppm", u::ppm, s.table.rate_ripple);
    if (auto v = table.Number("encoder_counts_per_rev", s.table.encoder_counts_per_rev)) {
      if (!(*v >= 0)) table.Fail("encoder_counts_per_rev", "must be >= 0 (0: ideal)");
      s.table.encoder_counts_per_rev = *v;
    }
    table.Finish();
    try {
      s.table.Validate();
    } catch (const ParameterError& e) {
      throw ConfigError(table.Where("") + "[table]: " + e.what());
    }
  }
  scenario::ReadGyro(top.Table("gyro"), s.gyro);

  scenario::TomlTableReader procedure = top.Table("procedure");
  if (procedure.present()) {
    scenario::ReadSi(procedure, "resolution_baseline_deg_per_h", u::deg_per_h,
                     s.procedure.resolution_baseline);
    if (auto v = procedure.Number("settle_s", s.procedure.settle_s)) s.procedure.settle_s = *v;
    if (auto v = procedure.Number("limit_recovery_s", s.procedure.limit_recovery_s))
      s.procedure.limit_recovery_s = *v;
    if (auto v = procedure.Number("record_s", s.procedure.record_s)) s.procedure.record_s = *v;
    if (auto v = procedure.Number("sample_rate_hz", s.procedure.sample_rate_hz))
      s.procedure.sample_rate_hz = *v;
    procedure.Finish();
  }
  try {
    s.procedure.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(procedure.Where("") + "[procedure]: " + e.what());
  }
  scenario::ReadSimulator(top.Table("simulation"), s.simulator);

  scenario::TomlTableReader reduction = top.Table("reduction");
  if (reduction.present()) {
    if (auto v = reduction.Number("threshold_fraction", s.reduction.threshold_fraction))
      s.reduction.threshold_fraction = *v;
    if (auto v = reduction.Number("limit_tolerance_percent"))
      s.reduction.limit_tolerance = *v / 100.0;
    if (auto v = reduction.Number("capture_tolerance_percent"))
      s.reduction.capture_tolerance = *v / 100.0;
    reduction.Finish();
    try {
      s.reduction.Validate();
    } catch (const ParameterError& e) {
      throw ConfigError(reduction.Where("") + "[reduction]: " + e.what());
    }
  }
  top.Finish();
  try {
    CheckCaptureRange(s);
  } catch (const ParameterError& e) {
    throw ConfigError(ladder_where + e.what());
  }
  return s;
}

}  // namespace gyrolab::jobs
