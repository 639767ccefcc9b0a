#include "gyrolab/io/record_series.h"

#include <cmath>
#include <numbers>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/io/analysis_input.h"
#include "gyrolab/records/csv.h"

namespace gyrolab::io {
namespace {

using ::testing::HasSubstr;

// Two positions of three samples at 10 Hz with a truth channel in SI.
constexpr const char* kRecord =
    "# gyrolab_record = 1\n"
    "# procedure = six-position-rate\n"
    "time_s,position,current_mA,truth_drift_si\n"
    "0,1,1.5,1e-6\n"
    "0.1,1,2.5,2e-6\n"
    "0.2,1,3.5,3e-6\n"
    "1.0,2,-1,4e-6\n"
    "1.1,2,-2,5e-6\n"
    "1.2,2,-3,6e-6\n";

records::TestRecord Record() {
  return records::ParseRecordCsv(kRecord, "rec.csv", /*latitude_from_caller=*/true);
}

SeriesReadOptions Channel(std::string name) {
  SeriesReadOptions o;
  o.format = SeriesFormat::kRecord;
  o.column = std::move(name);
  return o;
}

std::string Message(const records::TestRecord& record, const SeriesReadOptions& options) {
  try {
    RecordChannelSeries(record, "rec.csv", options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RecordSeries, CurrentChannelIsScaledPerMilliampereIntoTheDeclaredUnit) {
  SeriesReadOptions o = Channel("torquer_current");
  o.scale_factor_per_mA = 0.6;  // deg/h per mA
  const Series s = RecordChannelSeries(Record(), "rec.csv", o);
  ASSERT_EQ(s.values.size(), 6u);
  EXPECT_NEAR(s.values[0], 0.9, 1e-14);
  EXPECT_NEAR(s.values[5], -1.8, 1e-14);
  EXPECT_FALSE(s.si_values);
  EXPECT_EQ(s.column, "torquer_current");
  ASSERT_EQ(s.time_s.size(), 6u);
  EXPECT_DOUBLE_EQ(s.time_s[3], 1.0);
}

TEST(RecordSeries, OneSegmentKeepsItsSamplesAndTimes) {
  SeriesReadOptions o = Channel("torquer_current");
  o.scale_factor_per_mA = 2.0;
  o.segment = 2;
  const Series s = RecordChannelSeries(Record(), "rec.csv", o);
  ASSERT_EQ(s.values.size(), 3u);
  EXPECT_NEAR(s.values[1], -4.0, 1e-14);
  ASSERT_EQ(s.time_s.size(), 3u);
  EXPECT_DOUBLE_EQ(s.time_s[0], 1.0);
  // The time step of the segment gives the sample rate through the analysis input.
  EXPECT_NEAR(CheckTiming(s.time_s).nominal_period_s, 0.1, 1e-12);
}

TEST(RecordSeries, TruthChannelsAreSiAndOnlyTheSiUnitIsAccepted) {
  SeriesReadOptions o = Channel("drift");
  o.segment = 1;
  const Series s = RecordChannelSeries(Record(), "rec.csv", o);
  EXPECT_TRUE(s.si_values);
  EXPECT_DOUBLE_EQ(s.values[2], 3e-6);
  const AnalysisInput in = PrepareAnalysisInput(s, DataKind::kRate, "rad/s", 10.0, "deg/h");
  EXPECT_DOUBLE_EQ(in.rate[2], 3e-6);
  EXPECT_EQ(in.output_unit.name, "deg/h");
  try {
    PrepareAnalysisInput(s, DataKind::kRate, "deg/h", 10.0);
    FAIL() << "a non-SI unit for an SI channel must be refused";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("declare --units rad/s"));
  }
}

TEST(RecordSeries, BadRequestsGetOneMessageNamingTheFix) {
  const records::TestRecord record = Record();
  EXPECT_THAT(Message(record, Channel("")), HasSubstr("needs --channel"));
  EXPECT_THAT(Message(record, Channel("nope")),
              HasSubstr("no channel 'nope'; readout channels: torquer_current"));
  EXPECT_THAT(Message(record, Channel("torquer_current")), HasSubstr("give --scale-factor"));
  SeriesReadOptions factor_on_si = Channel("drift");
  factor_on_si.scale_factor_per_mA = 1.0;
  EXPECT_THAT(Message(record, factor_on_si), HasSubstr("holds SI values already"));
  SeriesReadOptions zero = Channel("torquer_current");
  zero.scale_factor_per_mA = 0.0;
  EXPECT_THAT(Message(record, zero), HasSubstr("finite, non-zero"));
  SeriesReadOptions segment = Channel("drift");
  segment.segment = 3;
  EXPECT_THAT(Message(record, segment), HasSubstr("the record has 2 segment(s): 1 = position 1"));
}

TEST(RecordSeries, CurrentChannelNames) {
  EXPECT_TRUE(IsCurrentChannel("torquer_current"));
  EXPECT_TRUE(IsCurrentChannel("true_current_A"));
  EXPECT_FALSE(IsCurrentChannel("true_scale_factor_rad_per_s_per_A"));
  EXPECT_FALSE(IsCurrentChannel("true_input_rate"));
}

TEST(RecordSeries, FormatNameIsRecord) {
  EXPECT_EQ(ParseSeriesFormat("record"), SeriesFormat::kRecord);
}

}  // namespace
}  // namespace gyrolab::io
