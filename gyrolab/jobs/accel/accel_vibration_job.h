#pragma once
// `gyrolab run` job "accel-vibration" (accel_vibration_scenario.h): the rung-3 captured
// pendulous accelerometer (BuildPendulousAccel) on lab::Shaker, IA up, through the dwells of
// procedures/catalog/accel_vibration.h, the record reduced by
// reduction/accel/vibration_rectification.h exactly as a lab file is, with the loop's natural
// frequency and damping ratio as a frequency-response test would give them. Truth: the closed
// form of instruments/accel/rectification_closed_form.h for this instrument (per dwell, the
// separated coefficients, the cross-axis coefficients).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/jobs/accel/accel_vibration_scenario.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/accel/vibration_rectification.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct AccelVibrationJobResult {
  reduction::accel::VibrationRectificationResult reduced;
  Figures figures;  // reduced.ToFigures() with the closed-form truths
  std::vector<std::string> notes;
  records::TestRecord record;
};

records::TestRecord SimulateAccelVibration(const AccelVibrationScenario& scenario);
// Reduction options for the scenario's instrument (loop f_n, ζ from its parameters).
reduction::accel::VibrationRectificationOptions AccelVibrationReductionOptions(
    const AccelVibrationScenario& scenario);
AccelVibrationJobResult RunAccelVibrationJob(const AccelVibrationScenario& scenario);

JobOutput RunAccelVibrationScenario(const scenario::ScenarioDocument& doc,
                                    std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
