#include "gyrolab/jobs/gyro/six_position_scenario.h"

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {

namespace u = gyrolab::units;

SixPositionScenario DefaultSixPositionScenario() {
  SixPositionScenario s;
  s.gyro = instruments::NavigationGradeFloatedGyro();
  s.stand.site = scenario::LabSite();  // the test lab (Wayne, NJ)
  s.simulator.step_ns = 100'000;       // 100 µs RK4
  return s;
}

SixPositionScenario ParseSixPositionScenario(std::string_view text, const std::string& source) {
  return ParseSixPositionScenario(scenario::ParseScenarioDocument(text, source));
}

SixPositionScenario ParseSixPositionScenario(const scenario::ScenarioDocument& doc) {
  SixPositionScenario s = DefaultSixPositionScenario();
  scenario::TomlTableReader top = doc.Reader();

  scenario::ReadSharedSections(top, "six-position-rate", s.name, s.seed, s.stand.site);

  scenario::TomlTableReader stand = top.Table("stand");
  if (stand.present()) {
    for (int axis = 0; axis < 3; ++axis) {
      const char* keys[] = {"misalignment_ia_arcsec", "misalignment_oa_arcsec",
                            "misalignment_sa_arcsec"};
      scenario::ReadSi(stand, keys[axis], u::arcsec, s.stand.mounting_misalignment[axis]);
    }
    stand.Finish();
  }
  scenario::ReadGyro(top.Table("gyro"), s.gyro);

  scenario::TomlTableReader procedure = top.Table("procedure");
  if (procedure.present()) {
    if (auto v = procedure.Number("settle_s", s.procedure.settle_s)) s.procedure.settle_s = *v;
    if (auto v = procedure.Number("record_s", s.procedure.record_s)) s.procedure.record_s = *v;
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
    if (auto v = reduction.Integer("batches", s.reduction.batches))
      s.reduction.batches = static_cast<int>(*v);
    reduction.Finish();
    try {
      s.reduction.Validate();
    } catch (const ParameterError& e) {
      throw ConfigError(reduction.Where("") + "[reduction]: " + e.what());
    }
  }
  top.Finish();
  return s;
}

SixPositionScenario LoadSixPositionScenario(const std::string& path) {
  return ParseSixPositionScenario(scenario::ReadScenarioText(path), path);
}

}  // namespace gyrolab::jobs
