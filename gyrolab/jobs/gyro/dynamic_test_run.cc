#include "gyrolab/jobs/gyro/dynamic_test_run.h"

#include <numbers>

#include <fmt/format.h>

#include "gyrolab/core/units.h"
#include "gyrolab/jobs/gyro/dynamic_test_job.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

JobOutput Common(const DynamicTestScenario& s, records::TestRecord record) {
  JobOutput out = StartJobOutput(s.name, s.procedure, s.seed);
  out.summary = fmt::format(
      "{}: f_n {:.4g} Hz, zeta {:.3g}, latitude {:.4f}°, seed {}, {} samples in {} segments",
      s.gyro.name, s.gyro.NaturalFrequency() / (2 * std::numbers::pi), s.gyro.DampingRatio(),
      (s.table.site.latitude_rad * u::rad).in(u::deg), s.seed, record.time_s.size(),
      record.segments.size());
  out.record = std::move(record);
  return out;
}

}  // namespace

JobOutput RunFrequencyResponseScenario(const scenario::ScenarioDocument& doc,
                                       std::optional<std::uint64_t> seed) {
  DynamicTestScenario s = ParseDynamicTestScenario(doc, "frequency-response");
  if (seed) s.seed = *seed;
  FrequencyResponseJobResult r = RunFrequencyResponseJob(s);
  JobOutput out = Common(s, std::move(r.record));
  out.figures = std::move(r.figures);
  out.notes = r.reduction.quality_flags;
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : r.reduction.points) {
    points.push_back({{"label", p.label},
                      {"frequency_hz", p.frequency_hz},
                      {"gain_V_per_deg_per_s", p.gain / (u::V / u::deg_per_s).si()},
                      {"phase_deg", units::DegreesFromRadians(p.phase_rad)},
                      {"model_phase_deg", units::DegreesFromRadians(p.model_phase_rad)}});
  }
  out.details["frequency_points"] = points;
  return out;
}

JobOutput RunStepResponseScenario(const scenario::ScenarioDocument& doc,
                                  std::optional<std::uint64_t> seed) {
  DynamicTestScenario s = ParseDynamicTestScenario(doc, "step-response");
  if (seed) s.seed = *seed;
  StepResponseJobResult r = RunStepResponseJob(s);
  JobOutput out = Common(s, std::move(r.record));
  out.figures = std::move(r.figures);
  out.notes = r.reduction.quality_flags;
  out.details["step_time_s"] = r.reduction.step_time_s;
  return out;
}

}  // namespace gyrolab::jobs
