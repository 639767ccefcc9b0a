#pragma once
// `gyrolab run` job "accel-threshold" (accel_threshold_scenario.h): the accelerometer of
// [accelerometer] (BuildPendulousAccel, rung 1 or 3) at the free end of lab::LoadedBeam
// "beam" (bending about PA, HA up at zero tilt: f_c = g (sin α, 0, cos α), the dividing
// head's kPa mounting of accel_dividing_head.h), two runs of
// procedures/catalog/accel_threshold.h:
//   threshold    the beam root tilted to null the instrument (α0 with the eq 101 indicated
//                acceleration zero: the centre of the dead band), trial loads 0, m1, 0, m2, ...
//   sensitivity  the root at sensitivity_base_tilt_deg (a large input), the same loads
// each reduced as a lab file is (reduction/accel/threshold.h) with K1 = the instrument's
// effective scale factor S (1 + dk1) ("prior knowledge of instrument scale factor", p. 62).
// Truth: the same runs simulated without bias noise and with the beam's true rigidity, reduced
// by the same code. Closed form (noise off): the dead band is the model's threshold, and the
// 50 %-rule threshold the smallest trial input ≥ a_th/(1 − fraction).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/jobs/accel/accel_threshold_scenario.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/records/test_record.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct AccelThresholdJobResult {
  Figures figures;  // "threshold.*", "sensitivity.*" (threshold.h figures)
  std::vector<std::string> notes;
  records::TestRecord record;  // the threshold run
  double null_base_tilt_rad = 0.0;
};

// The beam-root tilt α0 at which the instrument's indicated acceleration (eq 101 effective
// coefficients, no dead band, f_c = g (sin α, 0, cos α)) is zero, rad.
double NullBaseTilt(const AccelThresholdScenario& scenario);

AccelThresholdJobResult RunAccelThresholdJob(const AccelThresholdScenario& scenario);

JobOutput RunAccelThresholdScenario(const scenario::ScenarioDocument& doc,
                                    std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
