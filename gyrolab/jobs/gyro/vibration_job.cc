#include "gyrolab/jobs/gyro/vibration_job.h"

#include <cmath>
#include <complex>
#include <numbers>

#include <fmt/format.h>

#include "gyrolab/core/units.h"
#include "gyrolab/instruments/gyro/vibration_response.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;
using instruments::PeriodicRun;

Figure Drift(std::string name, double si, std::optional<double> truth_si, std::string what) {
  const double d = u::deg_per_h.si();
  Figure f{std::move(name), si / d, "deg/h", std::nan(""), std::nullopt, std::move(what)};
  if (truth_si) f.truth = *truth_si / d;
  return f;
}

}  // namespace

Figures RunVibrationJob(const VibrationScenario& s) {
  const double h = s.gyro.AngularMomentum();
  const instruments::AnisoelasticSuspension& b = s.bearings;
  Figures figures;
  const double s_coeff = instruments::AnisoelasticCoefficient(b, h);
  figures.push_back({"anisoelastic_coefficient", s_coeff / u::deg_per_h_per_g2.si(), "deg/h/g2",
                     std::nan(""), std::nullopt, "S = m²(1/K_s − 1/K_i)/H from the bearings"});
  const Eigen::Vector3d dir(std::sin(s.angle), 0.0, std::cos(s.angle));
  // Static load: the rotor at rest under a constant specific force.
  {
    PeriodicRun run;
    run.frequency_hz = 10.0;
    run.settle_periods = 0;
    run.average_periods = 1;
    const double m = instruments::SimulateAnisoelasticTorque(
        b, [&](double) { return (s.static_load * dir).eval(); }, run);
    figures.push_back(Drift("static_anisoelastic_drift", m / h,
                            instruments::Eq73Torque(b, s.static_load, s.angle) / h,
                            "rotor simulation under the static load; truth eq 73"));
  }
  if (s.sine.sine_amplitude > 0) {
    const lab::VibrationProfile v(s.sine);
    PeriodicRun run;
    run.frequency_hz = s.sine.sine_frequency_hz;
    run.settle_periods = static_cast<int>(s.sine.sine_frequency_hz / 10) + 20;
    run.average_periods = s.average_periods;
    const double m = instruments::SimulateAnisoelasticTorque(
        b, [&](double t) { return v.Acceleration(t); }, run);
    const double w = 2 * std::numbers::pi * s.sine.sine_frequency_hz;
    figures.push_back(
        Drift("sine_anisoelastic_drift", m / h,
              instruments::VibratoryAnisoelasticTorque(b, s.sine.sine_amplitude, w, s.angle) / h,
              "rotor simulation under the sine; truth eq 74 (steady state, damped)"));
  }
  if (!s.random.psd.empty()) {
    const lab::VibrationProfile v(s.random);
    PeriodicRun run;
    run.frequency_hz = s.random.random_resolution_hz / 2;  // common period 2/Δf
    run.settle_periods = 1;
    run.average_periods = 1;
    run.steps_per_period =
        static_cast<int>(std::ceil(20 * s.random.psd.back().frequency_hz / run.frequency_hz));
    const double m = instruments::SimulateAnisoelasticTorque(
        b, [&](double t) { return v.Acceleration(t); }, run);
    double expected = 0;
    for (std::size_t k = 0; k < v.random_frequencies().size(); ++k) {
      expected += instruments::VibratoryAnisoelasticTorque(
          b, v.random_amplitudes()[k], 2 * std::numbers::pi * v.random_frequencies()[k], s.angle);
    }
    figures.push_back(Drift("random_anisoelastic_drift", m / h, expected / h,
                            fmt::format("rotor simulation under {:.3g} g rms random; truth Σ eq 74",
                                        v.RandomRms() / u::g0.si())));
  }
  if (!s.coning.angular_amplitude.isZero(0)) {
    const lab::VibrationProfile v(s.coning);
    PeriodicRun run;
    run.frequency_hz = s.coning.angular_frequency_hz;
    run.settle_periods = static_cast<int>(s.coning.angular_frequency_hz) + 10;
    run.average_periods = s.average_periods;
    const instruments::ConingResponse r = instruments::SimulateConingFloat(
        s.gyro, instruments::GyroErrorMechanisms{}, [&](double t) { return v.AngularRate(t); },
        [&](double t) { return v.AngularAcceleration(t); }, run);
    const double w = 2 * std::numbers::pi * s.coning.angular_frequency_hz;
    const auto& a = s.coning.angular_amplitude;
    const auto& p = s.coning.angular_phase;
    const double closed = instruments::ConingRectifiedRate(s.gyro, std::polar(w * a[0], p[0]),
                                                           std::polar(w * a[2], p[2]), w);
    figures.push_back(Drift("rectified_drift", r.mean_indicated_rate, closed,
                            "coning float simulation; truth: linear closed form (eq 76)"));
    figures.push_back(Drift("rectified_drift_eq77",
                            -instruments::Eq77RectifiedRate(r.theta_peak, r.cross_rate_peak,
                                                            r.theta_phase - r.cross_rate_phase),
                            closed, "eq 77 from the simulated float amplitude and phase"));
  }
  return figures;
}

JobOutput RunVibrationScenario(const scenario::ScenarioDocument& doc,
                               std::optional<std::uint64_t> seed) {
  VibrationScenario scenario = ParseVibrationScenario(doc);
  if (seed) scenario.seed = scenario.random.seed = *seed;
  JobOutput out = StartJobOutput(scenario.name, "vibration", scenario.seed);
  out.figures = RunVibrationJob(scenario);
  if (scenario.shaker_test.enabled) {  // the gyro on the shaker: procedure, record, reduction
    ShakerTestOutcome shaker = RunShakerTest(scenario);
    out.figures.insert(out.figures.end(), shaker.figures.begin(), shaker.figures.end());
    out.notes = std::move(shaker.notes);
    out.details["shaker_test"] = std::move(shaker.details);
    out.record = std::move(shaker.record);
  }
  out.summary = fmt::format(
      "rotor {:.0f} g on bearings K_axial {:.3g} N/m, K_radial {:.3g} N/m; load at {:.1f}° from SA",
      scenario.bearings.rotor_mass * 1e3, scenario.bearings.axial_stiffness,
      scenario.bearings.radial_stiffness, units::DegreesFromRadians(scenario.angle));
  return out;
}

}  // namespace gyrolab::jobs
