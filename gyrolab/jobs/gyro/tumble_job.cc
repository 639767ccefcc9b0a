#include "gyrolab/jobs/gyro/tumble_job.h"

#include <cmath>

#include <fmt/format.h>

#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"
#include "gyrolab/instruments/gyro/captured_gyro.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"

namespace gyrolab::jobs {

namespace u = gyrolab::units;

void AttachTumbleTruth(const instruments::FloatedGyroParameters& gyro, const earth::Site& site,
                       double nominal_scale_factor, reduction::TumbleConfiguration configuration,
                       Figures& figures) {
  const double g = site.LocalGravity(), lat = site.latitude_rad;
  const bool polar = configuration == reduction::TumbleConfiguration::kPolar;
  const double G = polar ? g * std::cos(lat) : g;
  const double Ec = polar ? 0.0 : earth::kEarthRate * std::sin(lat);
  const double Es = polar ? 0.0 : -earth::kEarthRate * std::cos(lat);
  const double rho = nominal_scale_factor / gyro.RateScaleFactor();
  const double h = (1.0 * u::deg_per_h).si();
  const double U_i = gyro.mass_unbalance_ia, U_s = -gyro.mass_unbalance_sa;
  for (Figure& f : figures) {
    if (f.name == "R" || f.name == "a0") {
      f.truth = rho * gyro.fixed_drift / h;
    } else if (f.name == "MU_IA") {
      f.truth = rho * gyro.mass_unbalance_ia * g / h;
    } else if (f.name == "MU_SA") {
      f.truth = rho * gyro.mass_unbalance_sa * g / h;
    } else if (f.name == "S_IS") {
      f.truth = rho * gyro.anisoelastic * g * g / h;
    } else if (f.name == "S_II_SS") {
      f.truth = 0.0;
    } else if (f.name == "K_check") {
      f.truth = gyro.RateScaleFactor() / (u::deg_per_h / u::mA).si();
    } else if (f.name == "a1") {
      f.truth = rho * (Ec + U_s * G) / h;
    } else if (f.name == "b1") {
      f.truth = rho * (Es + U_i * G) / h;
    } else if (f.name == "b2") {
      f.truth = rho * gyro.anisoelastic * G * G / 2.0 / h;
    } else if (f.name.size() >= 2 && (f.name[0] == 'a' || f.name[0] == 'b') &&
               f.name.find_first_not_of("0123456789", 1) == std::string::npos) {
      f.truth = 0.0;  // a2 and every harmonic from the third on
    }
  }
}

TumbleRun RunTumble(const TumbleScenario& scenario, lab::TumbleAxis axis, std::uint64_t seed,
                    const reduction::TumbleResult* polar) {
  lab::TumbleTableParameters table = scenario.table;
  table.axis = axis;
  const auto gyro = instruments::BuildCapturedFloatedGyro(scenario.gyro, "gyro");
  const TimeNs sample_period = SecondsToNs(1.0 / scenario.procedure.sample_rate_hz);
  const lab::TestRig rig = lab::Mount(gyro, std::make_shared<lab::TumbleTable>("tumble", table),
                                      table.site, {{"torquer_current", sample_period}});
  procedures::RunOptions run;
  run.simulator = scenario.simulator;
  run.seed = seed;
  run.readouts = {{"torquer_current", 0, "torquer_current"},
                  {"tumble_table_angle", 0, "table_angle_rad"}};
  const auto configuration = axis == lab::TumbleAxis::kPolar
                                 ? reduction::TumbleConfiguration::kPolar
                                 : reduction::TumbleConfiguration::kEquatorial;
  TumbleRun result;
  result.record = procedures::Run(procedures::TumbleTest(scenario.procedure), rig, run);
  result.record.procedure = reduction::TumbleProcedureName(configuration);
  result.record.source = "simulation";
  for (records::Segment& s : result.record.segments) {
    s.orientation.ia_n = Eigen::Vector3d(0.0, 0.0, -1.0);  // Up at θ = 0
    s.orientation.oa_n = axis == lab::TumbleAxis::kPolar ? Eigen::Vector3d(1.0, 0.0, 0.0)
                                                         : Eigen::Vector3d(0.0, 1.0, 0.0);
  }
  reduction::TumbleOptions options = scenario.reduction;
  if (options.scale_factor == 0.0) options.scale_factor = scenario.gyro.RateScaleFactor();
  options.configuration = configuration;
  if (polar) {
    // U_i = MU_IA/g, U_s = −MU_SA/g, as the polar run reduced them through the same K.
    const double g = polar->local_gravity;
    options.known_mass_unbalance =
        Eigen::Vector2d(polar->mass_unbalance_ia.value / g, -polar->mass_unbalance_sa.value / g);
    options.known_mass_unbalance_sigma = Eigen::Vector2d(polar->mass_unbalance_ia.uncertainty / g,
                                                         polar->mass_unbalance_sa.uncertainty / g);
  }
  result.reduction = reduction::ReduceTumbleTest(result.record, options);
  result.figures = result.reduction.ToFigures();
  AttachTumbleTruth(scenario.gyro, table.site, options.scale_factor, configuration, result.figures);
  return result;
}

std::vector<TumbleRun> RunTumbleJob(const TumbleScenario& scenario) {
  std::vector<TumbleRun> runs;
  if (!scenario.both_axes) {
    runs.push_back(RunTumble(scenario, scenario.table.axis, scenario.seed));
    return runs;
  }
  runs.push_back(RunTumble(scenario, lab::TumbleAxis::kPolar, scenario.seed));
  const reduction::TumbleResult polar = runs.front().reduction;
  runs.push_back(RunTumble(scenario, lab::TumbleAxis::kEquatorial, scenario.seed + 1, &polar));
  return runs;
}

JobOutput RunTumbleScenarioText(const scenario::ScenarioDocument& doc,
                                std::optional<std::uint64_t> seed) {
  TumbleScenario scenario = ParseTumbleScenario(doc);
  if (seed) scenario.seed = *seed;
  std::vector<TumbleRun> runs = RunTumbleJob(scenario);
  JobOutput out = StartJobOutput(scenario.name, "tumble", scenario.seed);
  const bool prefix = runs.size() > 1;
  std::size_t samples = 0;
  for (TumbleRun& run : runs) {
    const std::string axis = run.reduction.configuration == reduction::TumbleConfiguration::kPolar
                                 ? "polar"
                                 : "equatorial";
    for (Figure f : run.figures) {
      if (prefix) f.name = axis + "." + f.name;
      out.figures.push_back(std::move(f));
    }
    for (const std::string& flag : run.reduction.quality_flags) {
      out.notes.push_back(prefix ? axis + ": " + flag : flag);
    }
    samples += run.record.time_s.size();
  }
  out.summary = fmt::format(
      "site latitude {:.4f}°, seed {}, {} run(s), {} samples; rung-3 capture loop on the tumble "
      "table",
      (scenario.table.site.latitude_rad * u::rad).in(u::deg), scenario.seed, runs.size(), samples);
  out.record = std::move(runs.back().record);
  return out;
}

}  // namespace gyrolab::jobs
