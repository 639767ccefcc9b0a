#pragma once
// The tumble job, end to end: scenario → captured gyro (rung 3) on the tumble table →
// tumble procedure → TestRecord → ReduceTumbleTest → figures with truth. With both axes the
// polar run comes first and its mass unbalance is handed to the equatorial reduction, which
// then checks the torquer scale factor against the earth rate alone.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/core/figure.h"
#include "gyrolab/jobs/gyro/tumble_scenario.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/gyro/tumble.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct TumbleRun {
  records::TestRecord record;
  reduction::TumbleResult reduction;
  Figures figures;  // with truth
};

// One configuration. The record's procedure is "tumble-polar"/"tumble-equatorial" and its
// segments carry the case orientation at θ = 0 (polar: IA Up, OA N; equatorial: IA Up, OA E).
// `polar`: a polar run's reduction whose mass unbalance goes into the equatorial K check.
TumbleRun RunTumble(const TumbleScenario& scenario, lab::TumbleAxis axis, std::uint64_t seed,
                    const reduction::TumbleResult* polar = nullptr);

std::vector<TumbleRun> RunTumbleJob(const TumbleScenario& scenario);

// What the reduction should recover from `gyro` read through nominal scale factor K_nom:
// ρ = K_nom/K_true times R, MU_IA = mu_ia·g, MU_SA = mu_sa·g, S_IS = S·g², and the harmonics
// (a0 = ρR, a1 = ρ(E_c − MU_SA·G/g), b1 = ρ(E_s + MU_IA·G/g), b2 = ρ S G²/2, others 0);
// K_check = K_true. Exact for an ideal table (no misalignment, ripple or encoder error).
void AttachTumbleTruth(const instruments::FloatedGyroParameters& gyro, const earth::Site& site,
                       double nominal_scale_factor, reduction::TumbleConfiguration configuration,
                       Figures& figures);

// `gyrolab run` job for [scenario] procedure = "tumble".
JobOutput RunTumbleScenarioText(const scenario::ScenarioDocument& doc,
                                std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
