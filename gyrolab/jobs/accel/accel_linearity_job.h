#pragma once
// `gyrolab run` job "accel-linearity" (accel_linearity_scenario.h): the accelerometer of
// [accelerometer] (BuildPendulousAccel, rung 1 or 3) mounted on lab::DividingHead "head"
// through lab::Mount, the multi-point tilt of procedures/catalog/accel_linearity.h simulated
// and the record reduced as a lab file is (reduction/accel/linearity.h: forms A and B, the
// two-cycle error, K2 and K3 from the harmonics; model_fit.h: the eq 101 fit of the terms the
// tilt axis determines — K0, K1, K2, K3 and M0, M1 about HA or N0, N1 about PA). Truth: the
// same procedure simulated again on the same instrument without bias noise and without dial
// errors, reduced by the same code.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/jobs/accel/accel_linearity_scenario.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/accel/linearity.h"
#include "gyrolab/reduction/accel/model_fit.h"
#include "gyrolab/reduction/accel/tilt_model_fit.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct AccelLinearityJobResult {
  Figures figures;  // "linearity.*" (linearity.h), "fit.*" (the eq 101 fit)
  std::vector<std::string> notes;
  records::TestRecord record;
};

// The reduction of a multi-point tilt record (shared with the test): tilt about HA
// (f_c = g (sin α, cos α, 0)) or PA (f_c = g (sin α, 0, cos α)), the fit's covariance with
// the dial's stated accuracy and the Birge ratio (tilt_model_fit.h). The job states the
// head's accuracy as the magnitudes of its [dividing_head] offset and eccentricity.
struct AccelLinearityReduction {
  reduction::accel::LinearityResult linearity;
  reduction::accel::ModelFitResult fit;
  Figures ToFigures() const;  // linearity.*, fit.*
};
// A stated slow bias wander (first-order Gauss-Markov, σ in m/s², τ in s) at the positions'
// mid-times, propagated to the linearity figures (tilt_model_fit.h MarkovCurrentModes);
// σ = 0: none stated.
struct TiltBiasWander {
  std::vector<double> mid_times_s;  // one per point
  double sigma_mps2 = 0.0;
  double tau_s = 0.0;
};
AccelLinearityReduction ReduceAccelLinearity(const std::vector<reduction::accel::TiltPoint>& points,
                                             double gravity_mps2,
                                             const reduction::accel::TiltFitOptions& fit,
                                             const TiltBiasWander& wander = {});

// Throws ParameterError for an inconsistent scenario (e.g. currents beyond the capture range).
AccelLinearityJobResult RunAccelLinearityJob(const AccelLinearityScenario& scenario);

JobOutput RunAccelLinearityScenario(const scenario::ScenarioDocument& doc,
                                    std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
