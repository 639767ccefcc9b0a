// The rocket sled: closed-form kinematics, station passage times, the specific force the
// mounted accelerometer sees (gravity per mounting), bad profiles.
#include "gyrolab/lab/sled.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::lab {
namespace {

constexpr double kG = units::g0.si();

TEST(SledProfile, TypicalRunLastsTenMinutesAndEndsAtRest) {
  const SledProfile p(TypicalSledRun());
  EXPECT_DOUBLE_EQ(p.duration_s(), 600.0);
  EXPECT_NEAR(p.Velocity(50.0), 80 * kG, 1e-9);
  EXPECT_NEAR(p.Velocity(290.0), 90 * kG, 1e-9);
  EXPECT_NEAR(p.Velocity(590.0), 0.0, 1e-9);
  // x = a t²/2 in the first thrust.
  EXPECT_NEAR(p.Position(30.0), 0.5 * 2 * kG * 400.0, 1e-9);
}

TEST(SledProfile, TimeAtPositionInvertsPosition) {
  const SledProfile p(TypicalSledRun());
  for (double t : {10.5, 30.0, 49.99, 120.0, 260.0, 285.0, 400.0, 560.0, 578.0}) {
    EXPECT_NEAR(p.TimeAtPosition(p.Position(t)), t, 1e-9) << t;
  }
  EXPECT_TRUE(std::isnan(p.TimeAtPosition(p.Position(600.0) + 1.0)));
}

TEST(Vms, StationsArePassedInOrderAtTheirTimes) {
  const SledProfile p(TypicalSledRun());
  VmsParameters vms;
  vms.timing_error_s = 0.0;
  vms.station_spacing_m = 1000.0;
  vms.first_station_m = 1000.0;
  const auto passes = SimulateVms(p, vms);
  ASSERT_GT(passes.size(), 100u);
  for (std::size_t i = 0; i < passes.size(); ++i) {
    EXPECT_NEAR(p.Position(passes[i].time_s), passes[i].position_m, 1e-6);
    if (i > 0) {
      EXPECT_GT(passes[i].time_s, passes[i - 1].time_s);
    }
  }
}

TEST(Sled, SpecificForceAlongIaIncludesGravityPerMounting) {
  SledParameters sp;
  sp.phases = {MakeSledPhase(1.0, 20.0), MakeSledPhase(1.0, -15.0)};
  sp.ia_pitch = units::RadiansFromDegrees(2.0);
  earth::Site site = earth::Site::AtDegrees(35.0);
  site.azimuth_rad = 0.3;
  auto sled = std::make_shared<Sled>("sled", site, sp);
  sim::DiagramBuilder b("rig");
  b.Add(sled);
  b.ExportOutput("sled", "f_ib_c", "f");
  b.ExportOutput("sled", "track_velocity", "v");
  sim::Simulator s(b.Build());
  const double g = site.LocalGravity(), th = sp.ia_pitch;
  s.AdvanceTo(kNsPerSecond / 2);
  auto f = s.Evaluate("f");
  EXPECT_NEAR(f[0], 20.0 * std::cos(th) + g * std::sin(th), 1e-9);  // IA
  EXPECT_NEAR(f[1], 0.0, 1e-9);                                     // PA level
  EXPECT_NEAR(f[2], 20.0 * std::sin(th) - g * std::cos(th), 1e-9);  // HA down
  s.AdvanceTo(3 * kNsPerSecond / 2);
  EXPECT_NEAR(s.Evaluate("f")[0], -15.0 * std::cos(th) + g * std::sin(th), 1e-9);
  EXPECT_NEAR(s.Evaluate("v")[0], 12.5, 1e-9);
}

TEST(Sled, RejectsProfilesThatReverseOrBreakTheGrid) {
  SledParameters sp;
  sp.phases = {MakeSledPhase(10.0, 5.0), MakeSledPhase(10.0, -6.0)};
  EXPECT_THROW(sp.Validate(), ParameterError);
  sp.phases = {MakeSledPhase(10.0005, 5.0)};
  EXPECT_THROW(sp.Validate(), ParameterError);
  sp.phases = {};
  EXPECT_THROW(sp.Validate(), ParameterError);
}

}  // namespace
}  // namespace gyrolab::lab
