#pragma once
// A lot of floated gyros as manufactured (handbook fig 17: 130 King-series gyros): each gyro
// drawn from a nominal design with Gaussian manufacturing tolerances, and each cold restart
// shifting its turn-on drift terms (the day-to-day changes "cold shutdown, no retrimming, no
// rebiasing" of fig 17). All spreads are 1σ, SI, in the units of the parameter they perturb.
#include "gyrolab/core/random.h"
#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"

namespace gyrolab::instruments {

struct GyroLotTolerances {
  // Gyro to gyro (drawn once per gyro).
  double fixed_drift = 0.0;        // σ of R, rad/s
  double mass_unbalance_ia = 0.0;  // σ of MU_IA per unit specific force, rad/s per m/s²
  double mass_unbalance_sa = 0.0;  // σ of MU_SA per unit specific force, rad/s per m/s²
  double torquer_scale_factor_relative = 0.0;  // σ of K_T / K_T,nominal − 1
  // Angle random walk: N = N_nominal · exp(σ_ln · z), a log-normal spread (N stays > 0).
  double angle_random_walk_log_sigma = 0.0;
  // Cold restart to cold restart (drawn at every turn-on).
  double restart_fixed_drift = 0.0;        // rad/s
  double restart_mass_unbalance_ia = 0.0;  // rad/s per m/s²
  double restart_mass_unbalance_sa = 0.0;  // rad/s per m/s²
  // Throws ParameterError naming a negative or non-finite spread.
  void Validate() const;
};

// One gyro of the lot: nominal + tolerances, drawn from `random`.
FloatedGyroParameters DrawGyro(const FloatedGyroParameters& nominal,
                               const GyroLotTolerances& tolerances, RandomStream& random);

// The same gyro after a cold restart: R, MU_IA and MU_SA shifted by fresh turn-on draws about
// the gyro's own (as-built) values.
FloatedGyroParameters ColdRestart(const FloatedGyroParameters& as_built,
                                  const GyroLotTolerances& tolerances, RandomStream& random);

}  // namespace gyrolab::instruments
