// Rate-gyro mass unbalance by turning the case 360° about OA (p. 6): simulated on the test
// stand, reduced, compared with the injected unbalances.
#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/core/units.h"
#include "gyrolab/instruments/gyro/rate_gyro.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/catalog/rate_gyro_rotation.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/reduction/gyro/rate_gyro_mass_unbalance.h"

namespace gyrolab {
namespace {

TEST(RateGyroMassUnbalance, RecoversBothUnbalancesWithinThreeSigma) {
  instruments::RateGyroParameters g = instruments::TypicalRateGyro();
  g.friction_torque = 0.0;  // its band ±M_f/H would add up to 0.01 °/s systematically
  g.pickoff_noise_density = 1e-3;
  lab::TestStandParameters stand;
  stand.site = earth::Site::AtDegrees(40.88);
  const lab::TestRig rig = lab::MountOnTestStand(instruments::BuildRateGyro(g, "gyro"), stand);
  procedures::RunOptions run;
  run.simulator.step_ns = 100'000;
  run.readouts = {{"pickoff_voltage", 0, "pickoff_voltage_V"}};
  run.truth = {};
  reduction::RateGyroMassUnbalanceOptions o;
  o.sensitivity = g.VoltageSensitivity();
  const double gl = stand.site.LocalGravity(), unit = units::deg_per_s.si();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    run.seed = seed;
    const auto record = procedures::Run(procedures::RateGyroRotationTest(), rig, run);
    const auto res = reduction::ReduceRateGyroMassUnbalance(record, o);
    EXPECT_NEAR(res.MU_IA.value, g.mass_unbalance_ia * gl, 3 * res.MU_IA.uncertainty);
    EXPECT_NEAR(res.MU_SA.value, g.mass_unbalance_sa * gl, 3 * res.MU_SA.uncertainty);
    EXPECT_LT(res.MU_IA.uncertainty, 0.01 * unit);
    EXPECT_GT(res.MU_IA.uncertainty, 0.0);
  }
}

}  // namespace
}  // namespace gyrolab
