#include "gyrolab/instruments/gyro/manufacturing.h"

#include <cmath>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/random.h"

namespace gyrolab::instruments {

void GyroLotTolerances::Validate() const {
  const std::pair<const char*, double> spreads[] = {
      {"fixed_drift", fixed_drift},
      {"mass_unbalance_ia", mass_unbalance_ia},
      {"mass_unbalance_sa", mass_unbalance_sa},
      {"torquer_scale_factor_relative", torquer_scale_factor_relative},
      {"angle_random_walk_log_sigma", angle_random_walk_log_sigma},
      {"restart_fixed_drift", restart_fixed_drift},
      {"restart_mass_unbalance_ia", restart_mass_unbalance_ia},
      {"restart_mass_unbalance_sa", restart_mass_unbalance_sa}};
  for (const auto& [name, value] : spreads) {
    Require(value >= 0 && std::isfinite(value), std::string("gyro lot tolerance ") + name,
            "must be a finite spread >= 0");
  }
  Require(torquer_scale_factor_relative < 0.2, "gyro lot tolerance torquer_scale_factor_relative",
          "must be below 0.2 (20 %)");
}

FloatedGyroParameters DrawGyro(const FloatedGyroParameters& nominal, const GyroLotTolerances& t,
                               RandomStream& random) {
  t.Validate();
  FloatedGyroParameters g = nominal;
  // Draw order is fixed: the same stream gives the same gyro.
  g.fixed_drift += t.fixed_drift * random.Gaussian();
  g.mass_unbalance_ia += t.mass_unbalance_ia * random.Gaussian();
  g.mass_unbalance_sa += t.mass_unbalance_sa * random.Gaussian();
  g.torquer_scale_factor *= 1.0 + t.torquer_scale_factor_relative * random.Gaussian();
  g.angle_random_walk *= std::exp(t.angle_random_walk_log_sigma * random.Gaussian());
  g.Validate();
  return g;
}

FloatedGyroParameters ColdRestart(const FloatedGyroParameters& as_built, const GyroLotTolerances& t,
                                  RandomStream& random) {
  t.Validate();
  FloatedGyroParameters g = as_built;
  g.fixed_drift += t.restart_fixed_drift * random.Gaussian();
  g.mass_unbalance_ia += t.restart_mass_unbalance_ia * random.Gaussian();
  g.mass_unbalance_sa += t.restart_mass_unbalance_sa * random.Gaussian();
  return g;
}

}  // namespace gyrolab::instruments
