#include "gyrolab/lab/sled.h"

#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "gyrolab/core/error.h"
#include "gyrolab/core/random.h"
#include "gyrolab/core/time.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_rate.h"

namespace gyrolab::lab {

SledPhase MakeSledPhase(double duration_s, double acceleration) {
  SledPhase p;
  p.duration_s = duration_s;
  p.acceleration = acceleration;
  return p;
}

void SledParameters::Validate() const {
  if (!(update_period_s >= 1e-6 && update_period_s <= 1.0)) {
    throw ParameterError("sled update_period_s: must be within 1 µs and 1 s");
  }
  if (!std::isfinite(case_roll)) throw ParameterError("sled case_roll: must be finite");
  if (phases.empty()) throw ParameterError("sled: the profile needs at least one phase");
  if (!(std::fabs(ia_pitch) <= units::RadiansFromDegrees(10.0))) {
    throw ParameterError("sled ia_pitch: must be within ±10 degrees");
  }
  double v = 0.0;
  for (std::size_t j = 0; j < phases.size(); ++j) {
    const SledPhase& p = phases[j];
    const std::string where = "sled phase " + std::to_string(j + 1) + ": ";
    if (!(p.duration_s > 0 && std::isfinite(p.duration_s))) {
      throw ParameterError(where + "duration must be > 0 s");
    }
    const double steps = p.duration_s / update_period_s;
    if (std::fabs(steps - std::round(steps)) > 1e-6 * steps) {
      throw ParameterError(where + "duration must be a whole number of update periods (" +
                           std::to_string(update_period_s) + " s)");
    }
    if (!std::isfinite(p.acceleration)) throw ParameterError(where + "acceleration not finite");
    v += p.acceleration * p.duration_s;
    if (v < -1e-9 * (1.0 + std::fabs(p.acceleration) * p.duration_s)) {
      throw ParameterError(where + "the sled would reverse (velocity " + std::to_string(v) +
                           " m/s at its end); shorten the brake or lower its deceleration");
    }
  }
}

SledParameters TypicalSledRun() {
  constexpr double g = units::g0.si();
  SledParameters p;
  // Velocities: 80 g·s after the first thrust, 70 after the coast, 30 after the brake, 90 after
  // the second thrust, 77.5 after the coast, 0 after the final brake (38.75 s at −2 g).
  p.phases = {MakeSledPhase(10.0, 0.0),         // on the pad, telemetry running
              MakeSledPhase(40.0, 2.0 * g),     // first thrust
              MakeSledPhase(200.0, -0.05 * g),  // coast against drag
              MakeSledPhase(20.0, -2.0 * g),    // water brake
              MakeSledPhase(20.0, 3.0 * g),     // second thrust
              MakeSledPhase(250.0, -0.05 * g),  // coast
              MakeSledPhase(38.75, -2.0 * g),   // water brake to rest
              MakeSledPhase(21.25, 0.0)};       // at rest: 600 s in all
  return p;
}

SledProfile::SledProfile(const SledParameters& parameters) : p_(parameters) {
  p_.Validate();
  double t = 0.0, v = 0.0, x = 0.0;
  for (const SledPhase& ph : p_.phases) {
    start_time_.push_back(t);
    start_velocity_.push_back(v);
    start_position_.push_back(x);
    x += v * ph.duration_s + 0.5 * ph.acceleration * ph.duration_s * ph.duration_s;
    v = std::max(0.0, v + ph.acceleration * ph.duration_s);
    t += ph.duration_s;
  }
  start_time_.push_back(t);
  start_velocity_.push_back(v);
  start_position_.push_back(x);
}

int SledProfile::PhaseAt(double t) const {
  const int n = static_cast<int>(p_.phases.size());
  if (t < 0.0) return -1;
  for (int j = 0; j < n; ++j) {
    if (t < start_time_[static_cast<std::size_t>(j) + 1]) return j;
  }
  return n;  // after the run: at rest
}

double SledProfile::Acceleration(double t) const {
  const int j = PhaseAt(t);
  if (j < 0 || j >= static_cast<int>(p_.phases.size())) return 0.0;
  return p_.phases[static_cast<std::size_t>(j)].acceleration;
}

double SledProfile::Velocity(double t) const {
  const int j = PhaseAt(t);
  if (j < 0) return 0.0;
  const auto k = static_cast<std::size_t>(j);
  if (j >= static_cast<int>(p_.phases.size())) return start_velocity_.back();
  return std::max(0.0, start_velocity_[k] + p_.phases[k].acceleration * (t - start_time_[k]));
}

double SledProfile::Position(double t) const {
  const int j = PhaseAt(t);
  if (j < 0) return 0.0;
  const auto k = static_cast<std::size_t>(j);
  if (j >= static_cast<int>(p_.phases.size())) {
    return start_position_.back() + start_velocity_.back() * (t - start_time_.back());
  }
  const double dt = t - start_time_[k];
  return start_position_[k] + start_velocity_[k] * dt + 0.5 * p_.phases[k].acceleration * dt * dt;
}

double SledProfile::TimeAtPosition(double s) const {
  const std::size_t n = p_.phases.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (s > start_position_[k + 1]) continue;
    // Solve x0 + v0·τ + a·τ²/2 = s for the first τ in [0, T]: τ = 2d / (v0 + √(v0² + 2a·d)),
    // the cancellation-free root.
    const double d = s - start_position_[k];
    const double v0 = start_velocity_[k], a = p_.phases[k].acceleration;
    const double disc = v0 * v0 + 2.0 * a * d;
    if (disc < 0.0 || v0 + std::sqrt(std::max(0.0, disc)) <= 0.0) {
      if (d <= 0.0) return start_time_[k];
      continue;
    }
    const double tau = 2.0 * d / (v0 + std::sqrt(disc));
    return start_time_[k] + std::min(tau, p_.phases[k].duration_s);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

void VmsParameters::Validate() const {
  if (!(station_spacing_m > 0)) throw ParameterError("VMS station_spacing_m: must be > 0");
  if (!(first_station_m >= 0)) throw ParameterError("VMS first_station_m: must be >= 0");
  if (!(timing_error_s >= 0)) throw ParameterError("VMS timing_error_s: must be >= 0");
  if (!(survey_error_m >= 0)) throw ParameterError("VMS survey_error_m: must be >= 0");
}

std::vector<StationPass> SimulateVms(const SledProfile& profile, const VmsParameters& vms) {
  vms.Validate();
  RandomStream random(vms.seed, "vms");
  std::vector<StationPass> passes;
  const double end = profile.Position(profile.duration_s());
  for (double s = vms.first_station_m; s < end; s += vms.station_spacing_m) {
    // The station stands at s + survey error; it is listed at s.
    const double actual = std::max(0.0, s + vms.survey_error_m * random.Gaussian());
    const double t = profile.TimeAtPosition(actual);
    if (!std::isfinite(t)) break;
    StationPass pass;
    pass.position_m = s;
    pass.time_s = t + vms.timing_error_s * random.Gaussian();
    passes.push_back(pass);
  }
  return passes;
}

Sled::Sled(std::string name, const earth::Site& site, const SledParameters& parameters)
    : Block(std::move(name)), profile_(parameters) {
  site.Validate();
  const double th = parameters.ia_pitch;
  Eigen::Matrix3d R_tc;
  R_tc.col(0) = Eigen::Vector3d(std::cos(th), 0.0, -std::sin(th));  // IA
  const Eigen::Vector3d pa(0.0, 1.0, 0.0), ha(std::sin(th), 0.0, std::cos(th));
  const double ph = parameters.case_roll;
  R_tc.col(1) = std::cos(ph) * pa + std::sin(ph) * ha;   // PA
  R_tc.col(2) = -std::sin(ph) * pa + std::cos(ph) * ha;  // HA
  const Eigen::Matrix3d R_nt =
      Eigen::AngleAxisd(site.azimuth_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  R_nc_ = R_nt * R_tc;
  track_n_ = R_nt.col(0);
  w_ie_c_ = R_nc_.transpose() * earth::EarthRateNed(site.latitude_rad);
  gravity_c_ = R_nc_.transpose() * Eigen::Vector3d(0.0, 0.0, -site.LocalGravity());
  w_ib_c_out_ = DeclareOutputPort("w_ib_c", 3);
  f_ib_c_out_ = DeclareOutputPort("f_ib_c", 3);
  R_nc_out_ = DeclareOutputPort("R_nc", 9);
  track_position_out_ = DeclareOutputPort("track_position");
  track_velocity_out_ = DeclareOutputPort("track_velocity");
  track_acceleration_out_ = DeclareOutputPort("track_acceleration");
  DeclareDiscreteState(1, SecondsToNs(parameters.update_period_s));
}

void Sled::DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                          RandomStream*) const {
  xd_next[0] = profile_.Acceleration(NsToSeconds(c.time_ns()));
}

void Sled::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  const double t = c.time_s();
  const double a = c.xd()[0];
  Eigen::Map<Eigen::Vector3d>(out[w_ib_c_out_].data()) = w_ie_c_;
  Eigen::Map<Eigen::Vector3d>(out[f_ib_c_out_].data()) =
      a * (R_nc_.transpose() * track_n_) + gravity_c_;
  Eigen::Map<Eigen::Matrix3d>(out[R_nc_out_].data()) = R_nc_;
  out.scalar(track_position_out_) = profile_.Position(t);
  out.scalar(track_velocity_out_) = profile_.Velocity(t);
  out.scalar(track_acceleration_out_) = a;
}

}  // namespace gyrolab::lab
