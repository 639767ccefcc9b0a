#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/catalog/six_position_rate.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/records/six_position.h"
#include "gyrolab/sim/block.h"

namespace gyrolab::procedures {
namespace {

// A stand-in instrument: outputs the case rate about IA as "torquer_current" (so the record
// holds exactly what the stand fed), zero random drift.
class RateProbe final : public sim::Block {
 public:
  RateProbe() : Block("probe") {
    w_ib_c_in_ = DeclareInputPort("w_ib_c", 3);
    f_ib_c_in_ = DeclareInputPort("f_ib_c", 3);
    DeclareTimeInvariantOutputs();
    torquer_current_out_ = DeclareOutputPort("torquer_current");
    random_drift_out_ = DeclareOutputPort("random_drift");
  }
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override {
    out.scalar(torquer_current_out_) = c.input(w_ib_c_in_)[0];
    out.scalar(random_drift_out_) = 0.0;
  }

 private:
  sim::InputPort w_ib_c_in_, f_ib_c_in_;
  sim::OutputPort torquer_current_out_, random_drift_out_;
};

TEST(SixPositionRateTest, ListsTheHandbookPositionsInOrder) {
  const Procedure p = SixPositionRateTest({.settle_s = 1, .record_s = 2, .sample_rate_hz = 10});
  ASSERT_EQ(p.steps.size(), 18u);
  const std::string sheet = p.Describe();
  EXPECT_NE(sheet.find("move: OA N, IA W, SA Down"), std::string::npos) << sheet;
  EXPECT_NE(sheet.find("move: OA Up, IA S, SA W"), std::string::npos) << sheet;
  EXPECT_NE(sheet.find("record 2 s at 10 Hz"), std::string::npos) << sheet;
}

TEST(Procedure, ValidateNamesTheBadStep) {
  Procedure p{"bad", {{"record first", 0, Record{1.0, 0.1}}}};
  try {
    p.Validate();
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("step 1 ('record first')"), std::string::npos);
  }
  Procedure q{
      "bad",
      {{"move", 1, MoveTo{records::SixPositionOrientation(1)}}, {"odd", 1, Record{1.05, 0.1}}}};
  EXPECT_THROW(q.Validate(), ParameterError);  // not a whole number of samples
  EXPECT_THROW(SixPositionRateTest({.settle_s = 0}), ParameterError);
}

TEST(Run, RecordsOneSegmentPerPositionWithTheStandsEarthRate) {
  lab::TestStandParameters stand;
  stand.site = earth::Site::AtDegrees(40.88);
  const lab::TestRig rig = lab::MountOnTestStand(std::make_shared<RateProbe>(), stand);
  const Procedure p = SixPositionRateTest({.settle_s = 0.5, .record_s = 2, .sample_rate_hz = 10});
  const records::TestRecord record = procedures::Run(p, rig, RunOptions{});
  ASSERT_EQ(record.segments.size(), 6u);
  const double we = 7.292115e-5, lat = units::RadiansFromDegrees(40.88);
  const double expected[6] = {
      0, 0, we * std::sin(lat), -we * std::sin(lat), we * std::cos(lat), -we * std::cos(lat)};
  for (int k = 0; k < 6; ++k) {
    const auto& s = record.segments[static_cast<std::size_t>(k)];
    EXPECT_EQ(s.position, k + 1);
    EXPECT_EQ(s.end - s.begin, 20u);  // 2 s at 10 Hz
    // Samples start exactly at the record step: settle 0.5 s after the previous record.
    EXPECT_NEAR(record.time_s[s.begin], 0.5 + k * 2.5, 1e-12);
    for (std::size_t i = s.begin; i < s.end; ++i) {
      EXPECT_NEAR(record.readouts[0].values[i], expected[k], 1e-18);
      EXPECT_NEAR(record.truth[0].values[i], expected[k], 1e-18);  // true_input_rate
    }
  }
}

// A stand-in fixture: spins the case about IA at the commanded "table_rate" (rad/s) plus a
// fed-back "trim" (rad/s), and reports the rate it turns at.
class ToyTable final : public sim::Block {
 public:
  ToyTable() : Block("table") {
    table_rate_in_ = DeclareInputPort("table_rate", 1);
    trim_in_ = DeclareInputPort("trim", 1);
    DeclareTimeInvariantOutputs();
    w_ib_c_out_ = DeclareOutputPort("w_ib_c", 3);
    f_ib_c_out_ = DeclareOutputPort("f_ib_c", 3);
    R_nc_out_ = DeclareOutputPort("R_nc", 9);
    measured_rate_out_ = DeclareOutputPort("measured_rate", 1);
  }
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override {
    const double rate = c.scalar_input(table_rate_in_) + c.scalar_input(trim_in_);
    for (int k = 0; k < 3; ++k) out[w_ib_c_out_][static_cast<std::size_t>(k)] = 0.0;
    out[w_ib_c_out_][0] = rate;
    for (double& v : out[f_ib_c_out_]) v = 0.0;
    for (std::size_t k = 0; k < 9; ++k) out[R_nc_out_][k] = (k % 4 == 0) ? 1.0 : 0.0;
    out.scalar(measured_rate_out_) = rate;
  }

 private:
  sim::InputPort table_rate_in_, trim_in_;
  sim::OutputPort w_ib_c_out_, f_ib_c_out_, R_nc_out_, measured_rate_out_;
};

// Feeds the table a constant 0.25 rad/s trim and reads 0.5 as "torquer_current"; no
// feedthrough from its case inputs, so the loop table → probe → table is not algebraic.
class TrimSource final : public sim::Block {
 public:
  TrimSource() : Block("probe") {
    w_ib_c_in_ = DeclareInputPort("w_ib_c", 3, /*feedthrough=*/false);
    f_ib_c_in_ = DeclareInputPort("f_ib_c", 3, /*feedthrough=*/false);
    DeclareTimeInvariantOutputs();
    torquer_current_out_ = DeclareOutputPort("torquer_current");
    trim_out_ = DeclareOutputPort("trim");
  }
  void CalcOutputs(const sim::BlockContext&, const sim::BlockOutputs& out) const override {
    out.scalar(torquer_current_out_) = 0.5;
    out.scalar(trim_out_) = 0.25;
  }

 private:
  sim::InputPort w_ib_c_in_, f_ib_c_in_;
  sim::OutputPort torquer_current_out_, trim_out_;
};

Procedure RateSteps(const std::vector<double>& rates) {
  Procedure p{"rate-steps", {}};
  for (std::size_t k = 0; k < rates.size(); ++k) {
    const int position = static_cast<int>(k + 1);
    p.steps.push_back(
        {"rate " + std::to_string(position), position, Command{"table_rate", {rates[k]}}});
    p.steps.push_back({"settle", position, Dwell{0.5}});
    p.steps.push_back({"record", position, Record{1.0, 0.1}});
  }
  return p;
}

TEST(Run, CommandStepsDriveAFixtureAndFeedbackClosesThroughTheInstrument) {
  const lab::TestRig rig = lab::Mount(std::make_shared<TrimSource>(), std::make_shared<ToyTable>(),
                                      earth::Site::AtDegrees(45.0), {}, {{"trim", "trim"}});
  EXPECT_TRUE(rig.attitude_input.empty());
  RunOptions options;
  options.readouts = {{"torquer_current", 0, "torquer_current"},
                      {"table_measured_rate", 0, "table_rate"}};
  options.truth = {{"case_rate", 0, "true_input_rate"}};
  const records::TestRecord record = procedures::Run(RateSteps({0.1, -0.2}), rig, options);
  ASSERT_EQ(record.segments.size(), 2u);
  const double expected[2] = {0.1 + 0.25, -0.2 + 0.25};
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& segment = record.segments[k];
    EXPECT_EQ(segment.end - segment.begin, 10u);
    for (std::size_t i = segment.begin; i < segment.end; ++i) {
      EXPECT_DOUBLE_EQ(record.readouts[0].values[i], 0.5);
      EXPECT_DOUBLE_EQ(record.readouts[1].values[i], expected[k]);
      EXPECT_DOUBLE_EQ(record.truth[0].values[i], expected[k]);
    }
  }
  EXPECT_NE(RateSteps({0.1}).Describe().find("set table_rate = 0.1"), std::string::npos);
}

TEST(Run, MoveToOnAFixtureWithoutAnAttitudeInputIsRefused) {
  const lab::TestRig rig = lab::Mount(std::make_shared<TrimSource>(), std::make_shared<ToyTable>(),
                                      earth::Site::AtDegrees(45.0), {}, {{"trim", "trim"}});
  Procedure p = RateSteps({0.1});
  p.steps.insert(p.steps.begin(), Step{"move", 0, MoveTo{}});
  RunOptions options;
  options.truth.clear();  // the probe has no random_drift
  EXPECT_THROW((void)procedures::Run(p, rig, options), ParameterError);
}

TEST(Procedure, ValidateRejectsACommandWithoutInputOrWithANonFiniteValue) {
  Procedure p = RateSteps({0.1});
  std::get<Command>(p.steps[0].action).input.clear();
  EXPECT_THROW(p.Validate(), ParameterError);
  p = RateSteps({std::nan("")});
  EXPECT_THROW(p.Validate(), ParameterError);
}

}  // namespace
}  // namespace gyrolab::procedures
