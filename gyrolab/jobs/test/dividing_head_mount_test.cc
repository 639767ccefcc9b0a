// The captured gyro (rung 3) on the dividing head through lab::Mount: at each dial angle the
// capture current is the earth rate along IA plus the drift, divided by K (eq 46 with the
// attitude of lab/dividing_head.h), i.e. earth rate and gravity reach the instrument through
// the fixture's attitude.
#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"
#include "gyrolab/instruments/gyro/captured_gyro.h"
#include "gyrolab/lab/dividing_head.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"

namespace gyrolab {
namespace {

TEST(DividingHeadMount, CaptureCurrentFollowsTheDialAngle) {
  instruments::FloatedGyroParameters g = instruments::NavigationGradeFloatedGyro();
  g.angle_random_walk = 0.0;
  g.markov_sigma = 0.0;
  lab::DividingHeadParameters head;
  head.site = earth::Site::AtDegrees(40.88);
  head.geometry.axis_n = Eigen::Vector3d(0, 1, 0);     // horizontal east-west axis
  head.geometry.case_ia_t = Eigen::Vector3d(1, 0, 0);  // IA in the dial plane (N at 0)
  head.geometry.case_oa_t = Eigen::Vector3d(0, 0, 1);  // OA along the axis (E)
  head.dial_error_offset = (20.0 * units::arcsec).si();
  const lab::TestRig rig = lab::Mount(instruments::BuildCapturedFloatedGyro(g, "gyro"),
                                      std::make_shared<lab::DividingHead>("head", head), head.site,
                                      {{"torquer_current", SecondsToNs(0.1)}});
  procedures::Procedure p{"dial", {}};
  const double angles[] = {0.0, 0.7, 1.9, -2.5};
  int k = 0;
  for (double a : angles) {
    ++k;
    p.steps.push_back({"dial", k, procedures::Command{lab::DividingHead::kDialAngle, {a}}});
    p.steps.push_back({"settle", k, procedures::Dwell{0.5}});
    p.steps.push_back({"record", k, procedures::Record{0.5, 0.1}});
  }
  procedures::RunOptions run;
  run.simulator.step_ns = 100'000;
  const records::TestRecord r = procedures::Run(p, rig, run);
  const double lat = head.site.latitude_rad, grav = head.site.LocalGravity();
  for (std::size_t s = 0; s < r.segments.size(); ++s) {
    const double phi = head.TrueAngle(angles[s]);
    // IA = cos φ N + sin φ Up; SA = IA × OA = IA × E = cos φ Down + sin φ N.
    const double w_ia = earth::kEarthRate * std::cos(lat - phi);
    const double a_i = grav * std::sin(phi);   // f = g Up
    const double a_s = -grav * std::cos(phi);  // Up · SA
    const double drift = g.fixed_drift - g.mass_unbalance_sa * a_i + g.mass_unbalance_ia * a_s +
                         g.anisoelastic * a_i * a_s;
    const double expected = (w_ia + drift) / g.RateScaleFactor();  // k3 = 0
    const auto& seg = r.segments[s];
    double mean = 0;
    for (std::size_t i = seg.begin; i < seg.end; ++i) mean += r.readouts[0].values[i];
    mean /= static_cast<double>(seg.end - seg.begin);
    EXPECT_NEAR(mean, expected, 1e-6 * std::fabs(expected) + 1e-9) << "dial " << angles[s];
  }
}

}  // namespace
}  // namespace gyrolab
