#pragma once
// Rocket sled on a straight level track (handbook p. 54, "Sled testing"): a fixture
// (lab/fixture.h contract) whose case moves along the track with a thrust/coast/brake profile
// of constant-acceleration phases, and the velocity measuring system (VMS) of precisely
// surveyed stations whose passage times are measured.
//
// Kinematics: phase j lasts T_j with track acceleration a_j; v(t), x(t) are the exact
// piecewise-linear and piecewise-quadratic integrals from rest at x = 0, t = 0. The sled
// never reverses (v ≥ 0 is checked), so every station is passed once.
// Track frame T: x forward along the track (heading = the site azimuth), y right, z down.
// Mounting: IA along the track pitched up by θ (rotation about PA), PA right, HA below:
//   IA = (cos θ, 0, −sin θ), PA = (0, 1, 0), HA = (sin θ, 0, cos θ)   in T
// and the case then rolled φ about IA: PA' = cos φ·PA + sin φ·HA, HA' = −sin φ·PA + cos φ·HA
// (φ = 180° reverses the cross axes, which separates eq 101's cross-axis terms).
//   R_nc = Rz(azimuth) · R_Tc,  f_ib_c = R_ncᵀ (a·x̂_T − (0, 0, g)),  w_ib_c = R_ncᵀ ω_ie_n
// so f_IA = a·cos θ + g·sin θ (f_ib_c includes gravity per mounting). The earth's rotation and
// the track's curvature are left out of the motion (a straight line on the local level).
// The acceleration is a discrete state: a(t_k) held over [t_k, t_k + update_period).
// No inputs (the run is scripted by its parameters). Outputs: w_ib_c (3), f_ib_c (3),
// R_nc (9), track_position (m), track_velocity (m/s),
// track_acceleration (m/s²): truth, exported by Mount as "<name>_track_...".
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/earth/site.h"
#include "gyrolab/sim/block.h"

namespace gyrolab::lab {

struct SledPhase {
  double duration_s = 0.0;
  double acceleration = 0.0;  // along the track, m/s² (thrust > 0, coast/brake < 0)
};

SledPhase MakeSledPhase(double duration_s, double acceleration);

struct SledParameters {
  std::vector<SledPhase> phases;
  double ia_pitch = 0.0;   // θ, IA above the track, rad
  double case_roll = 0.0;  // φ, the case rolled about IA, rad
  // The fixture holds the track acceleration over [t_k, t_k + period) (sample-and-hold at
  // the grid), so RK4 steps never straddle a phase change; phase durations that are whole
  // multiples of it are integrated exactly.
  double update_period_s = 1e-3;
  // Throws ParameterError: no phase, a non-positive duration, a non-finite acceleration, a
  // pitch beyond ±10°, or a profile on which the sled would reverse (phase index named).
  void Validate() const;
};

// A 10-minute run: two thrusts (+2 g, +3 g), coasts against drag (−0.05 g), water brakes (−2 g)
// ending at rest.
SledParameters TypicalSledRun();

// Closed-form kinematics of a validated profile.
class SledProfile {
 public:
  explicit SledProfile(const SledParameters& parameters);
  double duration_s() const { return start_time_.back(); }
  double Acceleration(double t) const;
  double Velocity(double t) const;
  double Position(double t) const;
  // Time the sled first reaches position s ≥ 0; NaN when it never does.
  double TimeAtPosition(double s) const;
  const SledParameters& parameters() const { return p_; }

 private:
  int PhaseAt(double t) const;
  SledParameters p_;
  std::vector<double> start_time_, start_velocity_, start_position_;  // per phase, plus end
};

// Velocity measuring system: stations every `station_spacing_m` from `first_station_m`, their
// passage times measured with a white timing error (1σ) and their positions surveyed with a
// white error (1σ, the station's true place differs from its listed position).
struct VmsParameters {
  double station_spacing_m = 200.0;
  double first_station_m = 200.0;
  double timing_error_s = 1e-6;
  double survey_error_m = 0.0;
  std::uint64_t seed = 1;
  void Validate() const;  // ParameterError for spacing ≤ 0, first < 0, negative errors
};

struct StationPass {
  double position_m = 0.0;  // listed (surveyed) station position along the track
  double time_s = 0.0;      // measured passage time
};

// The stations the sled passes during the run, in order.
std::vector<StationPass> SimulateVms(const SledProfile& profile, const VmsParameters& vms);

class Sled final : public sim::Block {
 public:
  Sled(std::string name, const earth::Site& site, const SledParameters& parameters);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                      RandomStream* random) const override;
  const SledProfile& profile() const { return profile_; }
  // R_nc of the mounting (constant along the straight track).
  const Eigen::Matrix3d& case_attitude() const { return R_nc_; }

 private:
  SledProfile profile_;
  Eigen::Matrix3d R_nc_;
  Eigen::Vector3d track_n_, w_ie_c_, gravity_c_;
  sim::OutputPort w_ib_c_out_, f_ib_c_out_, R_nc_out_, track_position_out_, track_velocity_out_,
      track_acceleration_out_;
};

}  // namespace gyrolab::lab
