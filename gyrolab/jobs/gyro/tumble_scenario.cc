#include "gyrolab/jobs/gyro/tumble_scenario.h"

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {

namespace u = gyrolab::units;

TumbleScenario DefaultTumbleScenario() {
  TumbleScenario s;
  s.gyro = instruments::NavigationGradeFloatedGyro();
  s.table.site = scenario::LabSite();
  s.simulator.step_ns = 200'000;
  return s;
}

TumbleScenario ParseTumbleScenario(std::string_view text, const std::string& source) {
  return ParseTumbleScenario(scenario::ParseScenarioDocument(text, source));
}

TumbleScenario ParseTumbleScenario(const scenario::ScenarioDocument& doc) {
  TumbleScenario s = DefaultTumbleScenario();
  scenario::TomlTableReader top = doc.Reader();

  scenario::ReadSharedSections(top, "tumble", s.name, s.seed, s.table.site);
  scenario::ReadGyro(top.Table("gyro"), s.gyro);

  scenario::TomlTableReader table = top.Table("table");
  if (table.present()) {
    if (auto v = table.String("axis")) {
      if (*v == "polar") {
        s.both_axes = false;
        s.table.axis = lab::TumbleAxis::kPolar;
      } else if (*v == "equatorial") {
        s.both_axes = false;
        s.table.axis = lab::TumbleAxis::kEquatorial;
      } else if (*v == "both") {
        s.both_axes = true;
      } else {
        table.Fail("axis", "must be \"polar\", \"equatorial\" or \"both\", not \"" + *v + "\"");
      }
    }
    const char* axis_keys[] = {"axis_misalignment_north_arcsec", "axis_misalignment_east_arcsec",
                               "axis_misalignment_down_arcsec"};
    const char* mount_keys[] = {"mounting_misalignment_ia_arcsec",
                                "mounting_misalignment_oa_arcsec",
                                "mounting_misalignment_sa_arcsec"};
    for (int i = 0; i < 3; ++i) {
      scenario::ReadSi(table, axis_keys[i], u::arcsec, s.table.axis_misalignment[i]);
      scenario::ReadSi(table, mount_keys[i], u::arcsec, s.table.mounting_misalignment[i]);
    }
    scenario::ReadSi(table, "rate_ripple_ppm", u::ppm, s.table.rate_ripple);
    scenario::ReadSi(table, "encoder_error_arcsec", u::arcsec, s.table.encoder_error);
    scenario::ReadSi(table, "encoder_error_phase_deg", u::deg, s.table.encoder_error_phase);
    table.Finish();
    try {
      s.table.Validate();
    } catch (const ParameterError& e) {
      throw ConfigError(table.Where("") + "[table]: " + e.what());
    }
  }

  scenario::TomlTableReader procedure = top.Table("procedure");
  if (procedure.present()) {
    if (auto v = procedure.String("motion")) {
      if (*v == "continuous") {
        s.procedure.motion = procedures::TumbleMotion::kContinuous;
      } else if (*v == "steps") {
        s.procedure.motion = procedures::TumbleMotion::kSteps;
      } else {
        procedure.Fail("motion", "must be \"continuous\" or \"steps\", not \"" + *v + "\"");
      }
    }
    scenario::ReadSi(procedure, "table_rate_deg_per_s", u::deg_per_s, s.procedure.table_rate,
                     scenario::Rule::kPositive);
    if (auto v = procedure.Integer("revolutions", s.procedure.revolutions)) {
      if (*v < 1 || *v > 1000) procedure.Fail("revolutions", "must be 1-1000 per direction");
      s.procedure.revolutions = static_cast<int>(*v);
    }
    if (auto v = procedure.Boolean("both_directions", s.procedure.both_directions))
      s.procedure.both_directions = *v;
    if (auto v = procedure.Integer("steps_per_revolution", s.procedure.steps_per_revolution)) {
      if (*v < 5 || *v > 3600) procedure.Fail("steps_per_revolution", "must be 5-3600");
      s.procedure.steps_per_revolution = static_cast<int>(*v);
    }
    if (auto v = procedure.Number("settle_s", s.procedure.settle_s)) s.procedure.settle_s = *v;
    if (auto v = procedure.Number("step_record_s", s.procedure.step_record_s))
      s.procedure.step_record_s = *v;
    if (auto v = procedure.Number("sample_rate_hz", s.procedure.sample_rate_hz))
      s.procedure.sample_rate_hz = *v;
    procedure.Finish();
    try {
      s.procedure.Validate();
    } catch (const ParameterError& e) {
      throw ConfigError(procedure.Where("") + "[procedure]: " + e.what());
    }
  }

  scenario::ReadSimulator(top.Table("simulation"), s.simulator);

  scenario::TomlTableReader reduction = top.Table("reduction");
  if (reduction.present()) {
    scenario::ReadSi(reduction, "nominal_scale_factor_deg_per_h_per_mA", u::deg_per_h / u::mA,
                     s.reduction.scale_factor, scenario::Rule::kPositive);
    if (auto v = reduction.Integer("harmonics", s.reduction.harmonics)) {
      if (*v < 2 || *v > 12) reduction.Fail("harmonics", "must be 2-12");
      s.reduction.harmonics = static_cast<int>(*v);
    }
    if (auto v = reduction.Integer("batches", s.reduction.batches)) {
      if (*v < 2 || *v > 1000) reduction.Fail("batches", "must be 2-1000");
      s.reduction.batches = static_cast<int>(*v);
    }
    if (auto v = reduction.Boolean("integrating_readout", s.reduction.integrating_readout))
      s.reduction.integrating_readout = *v;
    reduction.Finish();
  }
  top.Finish();
  return s;
}

}  // namespace gyrolab::jobs
