#include "gyrolab/jobs/gyro/torquer_linearity_job.h"

#include <cmath>

#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_rate.h"
#include "gyrolab/instruments/gyro/model_equation.h"
#include "gyrolab/jobs/gyro/servo_rig.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/records/servo_positions.h"

namespace gyrolab::jobs {

namespace u = gyrolab::units;

double ServoNullRate(const instruments::FloatedGyroParameters& gyro, const earth::Site& site,
                     int position) {
  const records::GyroOrientation o = records::ServoPositionOrientation(position);
  const Eigen::Vector3d w_n = earth::EarthRateNed(site.latitude_rad);
  const Eigen::Vector3d f_n(0, 0, -site.LocalGravity());
  return w_n.dot(o.ia_n) + instruments::SystematicDrift(gyro, f_n.dot(o.ia_n), f_n.dot(o.sa_n()));
}

void AttachTorquerLinearityTruth(const instruments::FloatedGyroParameters& gyro, double null_rate,
                                 double null_current_A, const std::vector<double>& steps_A,
                                 Figures& figures) {
  const double K = gyro.RateScaleFactor();
  const double k3 = gyro.torquer_cubic_nonlinearity;
  auto f = [&](double i) { return i + k3 * i * i * i; };
  double k_up = 0, k_down = 0;
  for (double d : steps_A) {
    k_up += K * (f(null_current_A + d) - f(null_current_A)) / d;
    k_down += K * (f(null_current_A) - f(null_current_A - d)) / d;
  }
  for (Figure& fig : figures) {
    if (fig.name == "K") fig.truth = K / (u::deg_per_h / u::mA).si();
    if (fig.name == "k3") fig.truth = k3;
    if (fig.name == "null_rate") fig.truth = null_rate / u::deg_per_h.si();
    if (fig.name == "asymmetry") fig.truth = 1e6 * (k_up - k_down) / (0.5 * (k_up + k_down));
  }
}

TorquerLinearityJobResult RunTorquerLinearityJob(const TorquerLinearityScenario& scenario) {
  TorquerLinearityJobResult result;
  procedures::TorquerLinearityOptions options = scenario.procedure;
  const double null_rate = ServoNullRate(scenario.gyro, scenario.site, scenario.position);
  // The operator sets the current that stops the table (linear torquer): i₀ = S₀/K.
  if (std::isnan(options.null_current_A)) {
    options.null_current_A = null_rate / scenario.gyro.RateScaleFactor();
  }
  result.null_current_A = options.null_current_A;
  const lab::ServoTableParameters table = TunedServoTable(
      scenario.gyro, scenario.site, scenario.servo_bandwidth_hz, scenario.table_errors);
  const lab::TestRig rig = MountOnServoTable(scenario.gyro, table);
  result.record = procedures::Run(procedures::TorquerLinearityTest(options), rig,
                                  ServoRunOptions(scenario.simulator, scenario.seed));
  result.record.source = "simulation";
  result.reduction = reduction::ReduceTorquerLinearity(result.record, scenario.reduction);
  result.figures = result.reduction.ToFigures();
  AttachTorquerLinearityTruth(scenario.gyro, null_rate, options.null_current_A, options.steps_A,
                              result.figures);
  return result;
}

}  // namespace gyrolab::jobs
