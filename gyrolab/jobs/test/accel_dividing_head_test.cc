// The accelerometer (rungs 1 and 3) on the dividing head through lab::Mount, turning about
// HA: at dial angle φ the specific force in case axes is g (sin φ, cos φ, 0) — the tilt test
// of handbook pp. 56-58 — and the metered force-coil current is the static capture of rung 1.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gyrolab/core/units.h"
#include "gyrolab/instruments/accel/captured_pendulous_accel.h"
#include "gyrolab/instruments/accel/model_equation_accel.h"
#include "gyrolab/lab/dividing_head.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"

namespace gyrolab {
namespace {

TEST(AccelDividingHead, MeteredCurrentIsTheStaticCaptureAtEachDialAngle) {
  instruments::PendulousAccelParameters p = instruments::InertialAccel();
  p.velocity_random_walk = p.markov_sigma = 0.0;
  lab::DividingHeadParameters head;
  head.site = earth::Site::AtDegrees(40.88);
  head.geometry.axis_n = Eigen::Vector3d(0, 1, 0);     // horizontal east-west axis
  head.geometry.case_ia_t = Eigen::Vector3d(1, 0, 0);  // IA north at dial 0
  head.geometry.case_oa_t = Eigen::Vector3d(0, 1, 0);  // PA up at dial 0: HA = IA × PA east
  head.dial_error_offset = (2.0 * units::arcsec).si();
  const double angles[] = {0.0, std::numbers::pi / 2, std::numbers::pi, -std::numbers::pi / 2, 0.5};
  for (int rung : {1, 3}) {
    const lab::TestRig rig = lab::Mount(instruments::BuildPendulousAccel(p, rung, "accel"),
                                        std::make_shared<lab::DividingHead>("head", head),
                                        head.site, {{"torquer_current", SecondsToNs(0.1)}});
    procedures::Procedure proc{"tilt", {}};
    int k = 0;
    for (double a : angles) {
      ++k;
      proc.steps.push_back({"dial", k, procedures::Command{lab::DividingHead::kDialAngle, {a}}});
      // Longer than one meter period: the first reading averages the period before it, which
      // must not hold the rung-3 loop's transient after the dial move.
      proc.steps.push_back({"settle", k, procedures::Dwell{0.2}});
      proc.steps.push_back({"record", k, procedures::Record{0.2, 0.1}});
    }
    procedures::RunOptions run;
    run.simulator.step_ns = rung == 3 ? 10'000 : 1'000'000;
    // An accelerometer's truth is its bias noise (procedures' default probes a gyro's drift).
    run.truth = {{"bias_noise", 0, "true_bias_noise"}};
    const records::TestRecord r = procedures::Run(proc, rig, run);
    ASSERT_EQ(r.segments.size(), std::size(angles));
    const double grav = head.site.LocalGravity();
    for (std::size_t s = 0; s < r.segments.size(); ++s) {
      const double phi = head.TrueAngle(angles[s]);
      const double expected = instruments::ForceCoilCurrent(
          p, grav * Eigen::Vector3d(std::sin(phi), std::cos(phi), 0.0));
      const auto& seg = r.segments[s];
      for (std::size_t i = seg.begin; i < seg.end; ++i) {
        EXPECT_NEAR(r.readouts[0].values[i], expected, 1e-11 * p.ScaleFactor() * grav)
            << "rung " << rung << " dial " << angles[s];
      }
    }
  }
}

}  // namespace
}  // namespace gyrolab
