#include "gyrolab/jobs/gyro/dynamic_test_job.h"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>  // cross()

#include "gyrolab/core/constants.h"
#include "gyrolab/core/second_order.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_rate.h"
#include "gyrolab/instruments/gyro/rate_gyro.h"
#include "gyrolab/jobs/truth.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

lab::TestRig Rig(const DynamicTestScenario& s) {
  return lab::Mount(instruments::BuildRateGyro(s.gyro, "gyro"),
                    std::make_shared<lab::OscillatingTable>("table", s.table), s.table.site);
}

procedures::RunOptions Options(const DynamicTestScenario& s) {
  procedures::RunOptions o;
  o.simulator = s.simulator;
  o.seed = s.seed;
  o.readouts = {{"table_encoder_angle", 0, "table_angle_rad"},
                {"table_rate", 0, "table_rate_rad_per_s"},
                {"pickoff_voltage", 0, "pickoff_voltage_V"}};
  o.truth = {{"float_angle", 0, "float_angle_rad"}, {"case_rate", 0, "input_rate_rad_per_s"}};
  return o;
}

// Segments carry the case orientation on the table at zero table angle.
void SetOrientation(const DynamicTestScenario& s, records::TestRecord& record) {
  for (auto& seg : record.segments) seg.orientation = {s.table.mount_ia, s.table.mount_oa};
}

// Time at which the unit step response first reaches `level`.
double FirstReach(double zeta, double wn, double level) {
  double lo = 0, hi = 1.0 / wn;
  while (second_order::StepResponse(zeta, wn, hi) < level) hi *= 2;
  for (int i = 0; i < 100; ++i) {  // bisection on the first rising edge
    const double mid = 0.5 * (lo + hi);
    (second_order::StepResponse(zeta, wn, mid) < level ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace

void AttachFrequencyResponseTruth(const instruments::RateGyroParameters& g, Figures& figures) {
  const double wn = g.NaturalFrequency(), zeta = g.DampingRatio();
  SetTruth(figures, "S", g.VoltageSensitivity() / (u::V / u::deg_per_s).si());
  SetTruth(figures, "f_n", wn / kTwoPi);
  SetTruth(figures, "zeta", zeta);
  SetTruth(figures, "J_over_B", g.gimbal_inertia / g.damping * 1e3);
}

void AttachStepResponseTruth(const instruments::RateGyroParameters& g, double rate_step,
                             double baseline_angle, Figures& figures) {
  const double wn = g.NaturalFrequency(), zeta = g.DampingRatio();
  // The pickoff's non-linearity bends the step: the large-signal sensitivity.
  const double v0 = instruments::RatePickoff::Voltage(g, baseline_angle);
  const double v1 =
      instruments::RatePickoff::Voltage(g, baseline_angle + g.AngleSensitivity() * rate_step);
  SetTruth(figures, "S_step", (v1 - v0) / rate_step / (u::V / u::deg_per_s).si());
  const double t90 = FirstReach(zeta, wn, 0.9);
  SetTruth(figures, "t_90", t90 * 1e3);
  SetTruth(figures, "t_rise", (t90 - FirstReach(zeta, wn, 0.1)) * 1e3);
  SetTruth(figures, "M_p", second_order::PeakOvershoot(zeta) * 100);
  if (zeta < 1) {
    SetTruth(figures, "t_peak", std::numbers::pi / (wn * std::sqrt(1 - zeta * zeta)) * 1e3);
    SetTruth(figures, "zeta", zeta);
    SetTruth(figures, "f_n", wn / kTwoPi);
  }
}

FrequencyResponseJobResult RunFrequencyResponseJob(const DynamicTestScenario& s) {
  FrequencyResponseJobResult r;
  r.record = procedures::Run(procedures::FrequencyResponseTest(s.frequency), Rig(s), Options(s));
  SetOrientation(s, r.record);
  r.reduction = reduction::ReduceFrequencyResponse(r.record);
  r.figures = r.reduction.ToFigures();
  AttachFrequencyResponseTruth(s.gyro, r.figures);
  return r;
}

StepResponseJobResult RunStepResponseJob(const DynamicTestScenario& s) {
  StepResponseJobResult r;
  r.record = procedures::Run(procedures::StepResponseTest(s.step), Rig(s), Options(s));
  SetOrientation(s, r.record);
  r.reduction = reduction::ReduceStepResponse(r.record);
  r.figures = r.reduction.ToFigures();
  // Baseline: earth rate and mass unbalance on IA with the table at rest, θ₀ = (H/K) ω₀.
  const Eigen::Vector3d w_n = earth::EarthRateNed(s.table.site.latitude_rad);
  const double g = s.table.site.LocalGravity();
  const Eigen::Vector3d ia = s.table.mount_ia, oa = s.table.mount_oa, sa = ia.cross(oa);
  const Eigen::Vector3d f_n(0, 0, -g);
  const double w0 =
      w_n.dot(ia) + s.gyro.mass_unbalance_ia * f_n.dot(sa) - s.gyro.mass_unbalance_sa * f_n.dot(ia);
  AttachStepResponseTruth(s.gyro, s.step.rate_step, s.gyro.AngleSensitivity() * w0, r.figures);
  return r;
}

}  // namespace gyrolab::jobs
