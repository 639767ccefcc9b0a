// The dividing-head accelerometer procedures on a rig: lab::DividingHead "head" holding a
// stand-in accelerometer whose current is S0 (K0 + a_i + M0 a_j + N0 a_k) (eq 101, linear
// terms): each segment's current follows the dial angle as
// docs/accelerometer/accelerometer-tilt-test.md states for rotation about HA (tilt) and about IA
// (hinge).
#include "gyrolab/procedures/catalog/accel_tilt.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/lab/dividing_head.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/sim/block.h"

namespace gyrolab::procedures {
namespace {

constexpr double kS0 = 1.5e-3, kK0 = 6e-5, kM0 = 4e-4, kN0 = -3e-5;

class ToyAccelerometer final : public sim::Block {
 public:
  explicit ToyAccelerometer(double g) : Block("accel"), g_(g) {
    w_ib_c_in_ = DeclareInputPort("w_ib_c", 3);
    f_ib_c_in_ = DeclareInputPort("f_ib_c", 3);
    DeclareTimeInvariantOutputs();
    torquer_current_out_ = DeclareOutputPort("torquer_current");
  }
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override {
    const auto f = c.input(f_ib_c_in_);
    out.scalar(torquer_current_out_) = kS0 * (kK0 + (f[0] + kM0 * f[1] + kN0 * f[2]) / g_);
  }

 private:
  double g_;
  sim::InputPort w_ib_c_in_, f_ib_c_in_;
  sim::OutputPort torquer_current_out_;
};

records::TestRecord RunOnHead(const Procedure& p, bool about_ia) {
  lab::DividingHeadParameters head;
  head.site = earth::Site::AtDegrees(40.88);
  head.geometry.axis_n = Eigen::Vector3d(0, 1, 0);  // horizontal, East; dial 0: table x = N
  if (about_ia) {
    head.geometry.case_ia_t = Eigen::Vector3d(0, 0, 1);  // IA along the axis
    head.geometry.case_oa_t = Eigen::Vector3d(1, 0, 0);  // PA north at 0°, so HA up
  } else {
    head.geometry.case_ia_t = Eigen::Vector3d(1, 0, 0);  // IA north at 0°, up at 90°
    head.geometry.case_oa_t = Eigen::Vector3d(0, 1, 0);  // PA up at 0°, HA along the axis
  }
  const double g = head.site.LocalGravity();
  const lab::TestRig rig = lab::Mount(std::make_shared<ToyAccelerometer>(g),
                                      std::make_shared<lab::DividingHead>("head", head), head.site);
  RunOptions run;
  run.readouts = {{"torquer_current", 0, "torquer_current"}, {"head_angle", 0, "head_angle_rad"}};
  run.truth = {};
  return Run(p, rig, run);
}

double SegmentMean(const records::TestRecord& r, std::size_t s, std::size_t channel) {
  double sum = 0;
  const auto& seg = r.segments[s];
  for (std::size_t i = seg.begin; i < seg.end; ++i) sum += r.readouts[channel].values[i];
  return sum / static_cast<double>(seg.end - seg.begin);
}

TEST(AccelTiltProcedure, FourPointCurrentsFollowTheTiltAboutHa) {
  DialTestOptions o;
  o.record_s = 1.0;
  o.settle_s = 0.5;
  const Procedure p = FourPointTiltTest(o, 2);
  ASSERT_EQ(p.steps.size(), 24u);
  const records::TestRecord r = RunOnHead(p, false);
  ASSERT_EQ(r.segments.size(), 8u);
  for (std::size_t s = 0; s < 8; ++s) {
    const double alpha = static_cast<double>(s % 4) * std::numbers::pi / 2;
    EXPECT_NEAR(SegmentMean(r, s, 1), alpha, 1e-12);
    // up in case axes (IA, PA, HA) = (sin α, cos α, 0)
    EXPECT_NEAR(SegmentMean(r, s, 0), kS0 * (kK0 + std::sin(alpha) + kM0 * std::cos(alpha)), 1e-12)
        << "segment " << s;
    EXPECT_EQ(r.segments[s].position, static_cast<int>(s) + 1);
  }
}

TEST(AccelTiltProcedure, HingeRotationAboutIa) {
  DialTestOptions o;
  o.record_s = 1.0;
  const records::TestRecord r = RunOnHead(HingeAxisTest(o), true);
  ASSERT_EQ(r.segments.size(), 2u);
  // up in case axes = (0, sin α, cos α): HA up at 0°, down at 180°.
  EXPECT_NEAR(SegmentMean(r, 0, 0), kS0 * (kK0 + kN0), 1e-12);
  EXPECT_NEAR(SegmentMean(r, 1, 0), kS0 * (kK0 - kN0), 1e-12);
}

TEST(AccelTiltProcedure, ContinuousRunAndBadOptions) {
  ContinuousZeroOptions c;
  c.dial.record_s = 1.0;
  c.stretches = 3;
  const records::TestRecord r = RunOnHead(ContinuousZeroRun(c), false);
  ASSERT_EQ(r.segments.size(), 3u);
  for (std::size_t s = 0; s < 3; ++s) {
    EXPECT_NEAR(SegmentMean(r, s, 0), kS0 * (kK0 + kM0), 1e-12);
  }
  DialTestOptions bad;
  bad.record_s = 0;
  EXPECT_THROW(FourPointTiltTest(bad), ParameterError);
  EXPECT_THROW(FourPointTiltTest({}, 0), ParameterError);
  c.stretches = 1;
  EXPECT_THROW(ContinuousZeroRun(c), ParameterError);
}

}  // namespace
}  // namespace gyrolab::procedures
