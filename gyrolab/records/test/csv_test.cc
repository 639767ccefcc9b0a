// Record CSV: reading, exact round trips, and one message "FILE:LINE: what; fix" per error.
#include "gyrolab/records/csv.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/records/six_position.h"

namespace gyrolab::records {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::StartsWith;

// Two doubles with the same bits (distinguishes -0 from 0; NaN never occurs here).
bool SameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

constexpr const char* kSixPositionText =
    "# gyrolab_record = 1\n"
    "# procedure = six-position-rate\n"
    "# latitude_deg = 40.88\n"
    "# gravity_mps2 = 9.80222\n"
    "# note: two samples per position\n"
    "time_s,position,current_mA,temperature_degC\n"
    "0,1,-0.4153,71.1\n"
    "1,1,-0.4149,71.1\n"
    "\n"
    "300, 2 , 0.7513 ,71.0\n"
    "301,2,0.7519,n/a\n"
    "600,3,-15.9,71.0\n"
    "601,3,-15.8,71.0\n"
    "# rotated the stand\n"
    "900,4,16.9,71.0\n"
    "901,4,17.0,71.0\n"
    "1200,5,19.1,71.0\n"
    "1201,5,19.0,71.0\n"
    "1500,6,-18.8,71.0\n"
    "1501,6,-18.9,71.0\n";

// Message of the InputError that parsing `text` as "bench.csv" throws ("" when none).
std::string ErrorOf(const std::string& text) {
  try {
    ParseRecordCsv(text, "bench.csv");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

// Every error message has the form "bench.csv:LINE: what is wrong; how to fix it".
void ExpectMessage(const std::string& text, int line, const std::string& what,
                   const std::string& fix) {
  const std::string message = ErrorOf(text);
  EXPECT_THAT(message, StartsWith("bench.csv:" + std::to_string(line) + ": ")) << message;
  EXPECT_THAT(message, MatchesRegex("bench\\.csv:[0-9]+: .+; .+")) << message;
  EXPECT_THAT(message, HasSubstr(what)) << message;
  EXPECT_THAT(message, HasSubstr(fix)) << message;
}

const std::string kHead = "# latitude_deg = 40.88\n";  // line 1 of the error-case files

TEST(ReadRecordCsv, ReadsASixPositionFileIntoSiteSegmentsAndTheCurrentChannel) {
  std::istringstream in(kSixPositionText);
  const TestRecord record = ReadRecordCsv(in, "bench.csv");
  EXPECT_EQ(record.source, "bench.csv");
  EXPECT_EQ(record.procedure, "six-position-rate");
  // Degrees to radians through units.h: the same double as the conversion done here.
  EXPECT_EQ(record.site.latitude_rad, (40.88 * units::deg).si());
  EXPECT_EQ(record.site.gravity_mps2, 9.80222);
  ASSERT_EQ(record.segments.size(), 6u);
  for (int p = 1; p <= 6; ++p) {
    const Segment& segment = record.segments[static_cast<std::size_t>(p - 1)];
    EXPECT_EQ(segment.position, p);
    EXPECT_EQ(segment.begin, static_cast<std::size_t>(2 * (p - 1)));
    EXPECT_EQ(segment.end, static_cast<std::size_t>(2 * p));
    EXPECT_EQ(segment.orientation.ia_n, SixPositionOrientation(p).ia_n);
    EXPECT_EQ(segment.orientation.oa_n, SixPositionOrientation(p).oa_n);
  }
  EXPECT_EQ(record.segments[2].label, "position 3 (OA N, IA Up, SA W)");
  const Channel& current = record.Readout("torquer_current");
  ASSERT_EQ(current.values.size(), 12u);
  // mA → A by moving the decimal point: exactly the double nearest to the decimal in amperes.
  EXPECT_EQ(current.values[0], -0.0004153);
  EXPECT_EQ(current.values[2], 0.0007513);
  EXPECT_EQ(current.values[4], -0.0159);
  EXPECT_EQ(record.time_s[11], 1501.0);
  EXPECT_TRUE(record.truth.empty());
}

TEST(ReadRecordCsv, AcceptsOrientationColumnsInAnySpellingAndCase) {
  const std::string text = kHead +
                           "ia,oa,current_mA\n"
                           "north,Up,19\n"
                           "N,UP,19.1\n"
                           "s,up,-18.9\n"
                           "E,Down,0.5\n";
  const TestRecord record = ParseRecordCsv(text, "bench.csv");
  ASSERT_EQ(record.segments.size(), 3u);
  EXPECT_EQ(record.segments[0].end, 2u);
  EXPECT_EQ(record.segments[0].position, 0);
  EXPECT_EQ(record.segments[0].orientation.ia_n, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(record.segments[2].orientation.oa_n, Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(record.segments[2].label, "segment 3 (OA Down, IA E, SA N)");
  EXPECT_TRUE(record.time_s.empty());
}

TEST(ReadRecordCsv, HandlesCrlfLineEndsAByteOrderMarkAndALeadingPlus) {
  const std::string text =
      "\xEF\xBB\xBF# latitude_deg = +40.88\r\nposition,current_mA\r\n5,+19.5\r\n5,19.5e0\r\n"
      "6,-19.5E+0\r\n1,1\r\n2,1\r\n3,1\r\n4,1";
  const TestRecord record = ParseRecordCsv(text, "bench.csv");
  EXPECT_EQ(record.site.latitude_rad, (40.88 * units::deg).si());
  EXPECT_EQ(record.Readout("torquer_current").values[0], 0.0195);
  EXPECT_EQ(record.Readout("torquer_current").values[1], 0.0195);
  EXPECT_EQ(record.Readout("torquer_current").values[2], -0.0195);
  EXPECT_EQ(record.segments.size(), 6u);
}

TEST(ReadRecordCsv, ConvertsTruthColumnsInEngineeringUnitsToSi) {
  const std::string text = kHead +
                           "position,current_mA,truth_drift_deg_per_h,truth_K_deg_per_h_per_mA,"
                           "truth_tilt_deg,truth_bias_mA,truth_rate_rad_per_s,truth_phase_si\n"
                           "1,1,3600,0.6,1,2.5,0.25,7\n";
  const TestRecord record = ParseRecordCsv(text, "bench.csv");
  ASSERT_EQ(record.truth.size(), 6u);
  // Names: engineering unit tokens become SI tokens; SI tokens stay; `si` is dropped.
  EXPECT_EQ(record.truth[0].quantity, "drift_rad_per_s");
  EXPECT_EQ(record.truth[1].quantity, "K_rad_per_s_per_A");
  EXPECT_EQ(record.truth[2].quantity, "tilt_rad");
  EXPECT_EQ(record.truth[3].quantity, "bias_A");
  EXPECT_EQ(record.truth[4].quantity, "rate_rad_per_s");
  EXPECT_EQ(record.truth[5].quantity, "phase");
  // Values: one multiplication by the units.h factor (or exact decimal shift for mA).
  EXPECT_EQ(record.truth[0].values[0], 3600.0 * units::deg_per_h.si());
  EXPECT_EQ(record.truth[1].values[0], 0.6 * units::deg_per_h_per_mA.si());
  EXPECT_EQ(record.truth[2].values[0], units::deg.si());
  EXPECT_EQ(record.truth[3].values[0], 0.0025);
  EXPECT_EQ(record.truth[4].values[0], 0.25);
  EXPECT_EQ(record.truth[5].values[0], 7.0);
}

// A record with awkward doubles: tiny, huge, negative zero, many digits.
TestRecord AwkwardRecord(std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  TestRecord record;
  record.procedure = "six-position-rate";
  record.site.latitude_rad = 0.71349;
  record.site.longitude_rad = -1.2917;
  record.site.height_m = 181.25;
  record.site.gravity_mps2 = 9.80222;
  const std::size_t per_position = 37;
  for (int p = 1; p <= 6; ++p) {
    Segment segment;
    segment.position = p;
    segment.begin = record.time_s.size();
    segment.end = segment.begin + per_position;
    segment.orientation = SixPositionOrientation(p);
    segment.label = std::to_string(100 + p);  // a label the reader does not reproduce
    record.segments.push_back(segment);
    for (std::size_t i = 0; i < per_position; ++i) record.time_s.push_back(mantissa(random) * 1e4);
  }
  const std::size_t n = record.time_s.size();
  Channel current{"torquer_current", {}};
  Channel drift{"drift_rad_per_s", {}};
  Channel phase{"phase", {}};
  Channel bias{"bias_deg", {}};  // an SI value whose name ends in an engineering token
  for (std::size_t i = 0; i < n; ++i) {
    current.values.push_back(mantissa(random) * std::pow(10.0, exponent(random)));
    drift.values.push_back(mantissa(random) * 1e-5);
    phase.values.push_back(mantissa(random));
    bias.values.push_back(mantissa(random) * 1e-300);
  }
  current.values[0] = -0.0;
  current.values[1] = 0.0;
  current.values[2] = std::numeric_limits<double>::denorm_min();
  current.values[3] = std::numeric_limits<double>::max() / 1e4;
  current.values[4] = 0.1;
  current.values[5] = 1.0 / 3.0;
  record.readouts = {current};
  record.truth = {drift, phase, bias};
  return record;
}

TEST(WriteRecordCsv, RoundTripIsBitExactForCurrentsTimesAndTruth) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const TestRecord original = AwkwardRecord(seed);
    std::ostringstream out;
    WriteRecordCsv(original, out);
    const TestRecord back = ParseRecordCsv(out.str(), "round-trip.csv");
    ASSERT_EQ(back.sample_count(), original.sample_count());
    const auto& a = original.readouts[0].values;
    const auto& b = back.Readout("torquer_current").values;
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_TRUE(SameBits(a[i], b[i])) << "current " << i << ": " << a[i] << " vs " << b[i];
      ASSERT_TRUE(SameBits(original.time_s[i], back.time_s[i])) << "time " << i;
    }
    ASSERT_EQ(back.truth.size(), original.truth.size());
    for (std::size_t c = 0; c < original.truth.size(); ++c) {
      EXPECT_EQ(back.truth[c].quantity, original.truth[c].quantity);
      for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_TRUE(SameBits(back.truth[c].values[i], original.truth[c].values[i]));
      }
    }
    ASSERT_EQ(back.segments.size(), original.segments.size());
    for (std::size_t k = 0; k < original.segments.size(); ++k) {
      EXPECT_EQ(back.segments[k].position, original.segments[k].position);
      EXPECT_EQ(back.segments[k].begin, original.segments[k].begin);
      EXPECT_EQ(back.segments[k].end, original.segments[k].end);
      EXPECT_EQ(back.segments[k].orientation.ia_n, original.segments[k].orientation.ia_n);
      EXPECT_EQ(back.segments[k].orientation.oa_n, original.segments[k].orientation.oa_n);
    }
    EXPECT_EQ(back.procedure, original.procedure);
    EXPECT_EQ(back.site.height_m, original.site.height_m);
    EXPECT_EQ(back.site.gravity_mps2, original.site.gravity_mps2);
    // Angles go through degrees (rad → deg → rad, two roundings): within 2 ulp.
    EXPECT_NEAR(back.site.latitude_rad, original.site.latitude_rad,
                2 * std::numeric_limits<double>::epsilon() * original.site.latitude_rad);
    EXPECT_NEAR(
        back.site.longitude_rad, original.site.longitude_rad,
        2 * std::numeric_limits<double>::epsilon() * std::fabs(original.site.longitude_rad));
  }
}

TEST(WriteRecordCsv, WritingWhatWasReadGivesTheSameTextAgain) {
  const TestRecord original = AwkwardRecord(7);
  std::ostringstream first, second;
  WriteRecordCsv(original, first);
  WriteRecordCsv(ParseRecordCsv(first.str(), "a.csv"), second);
  EXPECT_EQ(first.str(), second.str());
}

TEST(WriteRecordCsv, WritesCurrentsInMilliamperesAsPlainDecimals) {
  TestRecord record;
  record.site.latitude_rad = 0.5;
  record.readouts = {Channel{"torquer_current", {0.0125, -1.5e-9, 0.019, 12.0}}};
  Segment segment;
  segment.end = 4;
  record.segments = {segment};
  std::ostringstream out;
  WriteRecordCsv(record, out);
  // The default orientation is IA north, OA down.
  EXPECT_THAT(out.str(), HasSubstr("ia,oa,current_mA\nN,Down,12.5\nN,Down,-0.0000015\n"
                                   "N,Down,19\nN,Down,12000\n"));
}

TEST(WriteRecordCsv, RejectsWhatTheFormatCannotHold) {
  TestRecord record;
  record.site.latitude_rad = 0.5;
  record.readouts = {Channel{"torquer_current", {1.0, 2.0}}};
  Segment segment;
  segment.end = 2;
  segment.orientation.ia_n = Eigen::Vector3d(std::sqrt(0.5), 0.0, std::sqrt(0.5));
  segment.orientation.oa_n = Eigen::Vector3d(0.0, 1.0, 0.0);
  record.segments = {segment};
  std::ostringstream out;
  EXPECT_THROW(WriteRecordCsv(record, out), ParameterError);  // axis not along N/E/S/W/Up/Down
  record.segments[0].orientation = GyroOrientation{};
  record.segments[0].end = 1;
  EXPECT_THROW(WriteRecordCsv(record, out), ParameterError);  // sample 1 outside every segment
  record.segments[0].end = 2;
  record.readouts.push_back(Channel{"pickoff,voltage", {0.0, 0.0}});
  EXPECT_THROW(WriteRecordCsv(record, out), ParameterError);  // a comma in a channel name
  record.time_s = {0.0, 1.0};
  record.readouts.clear();
  EXPECT_THROW(WriteRecordCsv(record, out), ParameterError);  // no readout at all
}

TEST(ReadRecordCsv, ReadsReadoutColumnsInEngineeringUnitsToSi) {
  const TestRecord record = ParseRecordCsv(
      kHead +
          "position,ia,oa,readout_table_rate_deg_per_s,readout_pickoff_V,readout_angle_si\n"
          "1,Up,N,10,0.5,2\n"
          "2,Up,N,-10,-0.5,3\n",
      "bench.csv");
  ASSERT_EQ(record.readouts.size(), 3u);
  EXPECT_EQ(record.readouts[0].quantity, "table_rate_rad_per_s");
  EXPECT_DOUBLE_EQ(record.readouts[0].values[1], -10.0 * units::deg_per_s.si());
  EXPECT_EQ(record.readouts[1].quantity, "pickoff_V");
  EXPECT_EQ(record.readouts[2].quantity, "angle");
  EXPECT_EQ(record.segments.size(), 2u);
  EXPECT_THROW((void)record.Readout("torquer_current"), InputError);
}

TEST(WriteRecordCsv, RoundTripKeepsEveryReadoutChannelBitExact) {
  TestRecord record;
  record.site.latitude_rad = 0.5;
  record.readouts = {Channel{"torquer_current", {1e-3, -2.5e-4}},
                     Channel{"table_rate_rad_per_s", {0.1, 1.0 / 3.0}},
                     Channel{"encoder_angle", {std::nextafter(1.0, 2.0), -0.0}}};
  Segment segment;
  segment.position = 1;
  segment.end = 2;
  record.segments = {segment};
  std::ostringstream out;
  WriteRecordCsv(record, out);
  EXPECT_THAT(out.str(), HasSubstr("position,ia,oa,current_mA,readout_table_rate_rad_per_s,"
                                   "readout_encoder_angle_si\n"));
  const TestRecord back = ParseRecordCsv(out.str(), "back.csv");
  ASSERT_EQ(back.readouts.size(), 3u);
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(back.readouts[c].quantity, record.readouts[c].quantity);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_TRUE(SameBits(back.readouts[c].values[i], record.readouts[c].values[i]))
          << c << " " << i;
    }
  }
}

TEST(LoadRecordCsv, ReadsTheExampleSixPositionFile) {
  const TestRecord record =
      LoadRecordCsv(std::string(GYROLAB_SOURCE_DIR) + "/examples/data/six_position_currents.csv");
  EXPECT_EQ(record.procedure, "six-position-rate");
  EXPECT_EQ(record.site.latitude_rad, (40.88 * units::deg).si());
  ASSERT_EQ(record.segments.size(), 6u);
  for (const Segment& segment : record.segments) EXPECT_EQ(segment.end - segment.begin, 20u);
}

TEST(LoadRecordCsv, NamesAFileThatCannotBeOpened) {
  try {
    LoadRecordCsv("/nonexistent/currents.csv");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), StartsWith("/nonexistent/currents.csv:1: cannot open the file"));
    EXPECT_THAT(error.what(), HasSubstr("; check the path"));
  }
}

// ---- one test per error, each checking FILE:LINE, what is wrong and the fix ----------------

TEST(ReadRecordCsvErrors, EmptyFile) {
  ExpectMessage("", 1, "the file is empty", "needs a header row");
  ExpectMessage("\n  \n", 1, "the file is empty", "needs a header row");
}

TEST(ReadRecordCsvErrors, MetadataWithoutAHeader) {
  ExpectMessage(kHead + "# procedure = six-position-rate\n", 2, "no header row",
                "add a header row");
}

TEST(ReadRecordCsvErrors, HeaderWithoutRows) {
  ExpectMessage(kHead + "position,current_mA\n\n", 2, "no data rows", "add one row per sample");
}

TEST(ReadRecordCsvErrors, MissingCurrentColumnNamesTheColumnsThereAre) {
  ExpectMessage(kHead + "time_s,position\n0,1\n", 2, "missing column 'current_mA'",
                "add the torquer (capture) current in mA, or readout_<quantity>_<unit> columns "
                "(header has: time_s, position)");
  ExpectMessage(kHead + "position,readout_rate\n1,1\n", 2,
                "readout column 'readout_rate' has no quantity and unit",
                "name it readout_<quantity>_<unit>");
  ExpectMessage(kHead + "position,current_mA,readout_torquer_current_si\n1,1,1\n", 2,
                "gives readout channel 'torquer_current' a second time", "keep one column");
  ExpectMessage(kHead + "position,current_ma\n1,1\n", 2,
                "found 'current_ma': column names are case-sensitive", "add the torquer");
}

TEST(ReadRecordCsvErrors, MissingPositionAndOrientation) {
  ExpectMessage(kHead + "time_s,current_mA\n0,1\n", 2, "missing column 'position'",
                "add the handbook position number 1-6, or 'ia' and 'oa'");
}

TEST(ReadRecordCsvErrors, SixPositionFileWithOrientationsButNoPositionNumbers) {
  ExpectMessage(kHead + "# procedure = six-position-rate\nia,oa,current_mA\nW,N,1\n", 3,
                "missing column 'position'", "numbers its positions 1-6");
}

TEST(ReadRecordCsvErrors, InputAxisWithoutOutputAxis) {
  ExpectMessage(kHead + "ia,current_mA\nN,1\n", 2, "column 'ia' is given without 'oa'",
                "give both");
}

TEST(ReadRecordCsvErrors, DuplicateAndUnnamedColumns) {
  ExpectMessage(kHead + "position,current_mA,current_mA\n1,1,1\n", 2,
                "duplicate column 'current_mA' (columns 2 and 3)", "unique name");
  ExpectMessage(kHead + "position,current_mA,\n1,1,\n", 2, "column 3 of the header has no name",
                "name every column");
}

TEST(ReadRecordCsvErrors, NonNumericCellIsQuotedWithItsColumn) {
  ExpectMessage(kHead + "position,current_mA\n1,1\n1,12.3.4\n", 4,
                "cell '12.3.4' in column 'current_mA' is not a number",
                "write the torquer current");
  ExpectMessage(kHead + "time_s,position,current_mA\nzero,1,1\n", 3,
                "cell 'zero' in column 'time_s' is not a number", "the sample time in seconds");
  ExpectMessage(kHead + "position,current_mA\n1,\n", 3, "empty cell in column 'current_mA'",
                "give every row a value");
}

TEST(ReadRecordCsvErrors, NanAndInfinityAreRejected) {
  ExpectMessage(kHead + "position,current_mA\n1,NaN\n", 3,
                "cell 'NaN' in column 'current_mA' is not finite", "replace it with a measured");
  ExpectMessage(kHead + "position,current_mA\n1,-inf\n", 3, "'-inf'", "replace it");
  ExpectMessage(kHead + "time_s,position,current_mA\n1e999,1,1\n", 3, "'1e999'", "replace it");
}

TEST(ReadRecordCsvErrors, PositionOutsideOneToSix) {
  ExpectMessage(kHead + "position,current_mA\n7,1\n", 3, "position '7' in column 'position'",
                "number the six-position test positions 1-6");
  ExpectMessage(kHead + "position,current_mA\n2.5,1\n", 3, "is not an integer 1-6", "1-6");
  ExpectMessage(kHead + "position,current_mA\n0,1\n", 3, "is not an integer 1-6", "1-6");
  // With ia/oa, numbers >= 0 are allowed, but not negative ones.
  ExpectMessage(kHead + "position,ia,oa,current_mA\n-1,N,Up,1\n", 3, "not an integer >= 0",
                "number the positions");
}

TEST(ReadRecordCsvErrors, RowWithTheWrongNumberOfCells) {
  ExpectMessage(kHead + "position,current_mA\n1,1\n1,1,2\n", 4,
                "row has 3 cells but the header (line 2) has 2 columns", "one cell per column");
  ExpectMessage(kHead + "position,current_mA\n1\n", 3, "row has 1 cells", "one cell per column");
}

TEST(ReadRecordCsvErrors, PositionInTwoSeparateRuns) {
  ExpectMessage(kHead + "position,current_mA\n1,1\n1,1\n2,1\n1,1\n", 6,
                "position 1 (OA N, IA W, SA Down) appears again after its run on lines 3-4",
                "keep each position's rows together");
}

TEST(ReadRecordCsvErrors, BadMetadataValues) {
  ExpectMessage("# latitude_deg = north\nposition,current_mA\n1,1\n", 1,
                "metadata latitude_deg = 'north' is not a number", "latitude in degrees");
  ExpectMessage("# latitude_deg = 95\nposition,current_mA\n1,1\n", 1, "outside [-90, 90]",
                "north positive");
  ExpectMessage(kHead + "# gravity_mps2 = 980.2\nposition,current_mA\n1,1\n", 2,
                "gravity_mps2 = '980.2' is out of range", "local gravity in m/s²");
  ExpectMessage(kHead + "# height_m = nan\nposition,current_mA\n1,1\n", 2,
                "height_m = 'nan' is not finite", "height above the WGS84 ellipsoid");
  ExpectMessage("# gyrolab_record = 2\n" + kHead + "position,current_mA\n1,1\n", 1,
                "not a format version this reader knows", "'# gyrolab_record = 1'");
  ExpectMessage(kHead + "# latitude_deg = 41\nposition,current_mA\n1,1\n", 2,
                "latitude_deg is given again (first at line 1)", "one line per key");
  ExpectMessage(kHead + "# latitude = 41\nposition,current_mA\n1,1\n", 2,
                "unknown metadata key 'latitude'", "correct the key");
  ExpectMessage(kHead + "# procedure =\nposition,current_mA\n1,1\n", 2, "procedure is empty",
                "name the procedure");
}

TEST(ReadRecordCsvErrors, MissingLatitude) {
  ExpectMessage("# procedure = six-position-rate\nposition,current_mA\n1,1\n", 2,
                "latitude_deg is missing", "add '# latitude_deg = <degrees north>'");
}

TEST(ReadRecordCsvErrors, MetadataAfterTheHeader) {
  ExpectMessage(kHead + "position,current_mA\n1,1\n# gravity_mps2 = 9.8\n", 4,
                "after the header row", "move it above the header (line 2)");
}

TEST(ReadRecordCsvErrors, BadOrParallelDirections) {
  ExpectMessage(kHead + "ia,oa,current_mA\nNorth,Up,1\nNort,Up,1\n", 4,
                "cell 'Nort' in column 'ia' is not a direction", "write N, E, S, W, Up or Down");
  ExpectMessage(kHead + "ia,oa,current_mA\nN,S,1\n", 3, "ia 'N' and oa 'S' are not perpendicular",
                "different axes");
}

TEST(ReadRecordCsvErrors, TruthColumnWithoutAUnit) {
  ExpectMessage(kHead + "position,current_mA,truth_drift\n1,1,1\n", 2,
                "truth column 'truth_drift' has no quantity and unit",
                "name it truth_<quantity>_<unit>");
  ExpectMessage(kHead + "position,current_mA,truth_deg\n1,1,1\n", 2, "'truth_deg'",
                "truth_<quantity>_<unit>");
}

TEST(ReadRecordCsv, IgnoresUnknownColumnsAndFreeComments) {
  const std::string text = kHead +
                           "# operator: J. Smith, K = 0.6 expected\n"
                           "position,temperature_degC,current_mA,notes\n"
                           "1,hot,1.5,\"quoted, text\"\n";
  // The quoted cell holds a comma, so the row has 5 cells: quoting is not supported.
  ExpectMessage(text, 4, "row has 5 cells", "one cell per column");
  const TestRecord record = ParseRecordCsv(kHead +
                                               "# operator: J. Smith, K = 0.6 expected\n"
                                               "position,temperature_degC,current_mA,notes\n"
                                               "1,hot,1.5,anything\n",
                                           "bench.csv");
  EXPECT_EQ(record.Readout("torquer_current").values[0], 0.0015);
}

TEST(ReadRecordCsv, ReadsALargeFileCompletely) {
  // 600k rows (~20 MB) in six positions. Throughput is measured in bench/parse_bench.cc, not
  // here (unit tests are not timed).
  std::string text = "# latitude_deg = 40.88\ntime_s,position,current_mA,temperature_degC\n";
  text.reserve(24'000'000);
  for (int p = 1; p <= 6; ++p) {
    for (int i = 0; i < 100'000; ++i) {
      text += std::to_string(i + 100'000 * p) + ".25," + std::to_string(p) + ",-15.912345678," +
              "71.125\n";
    }
  }
  const TestRecord record = ParseRecordCsv(text, "big.csv");
  EXPECT_EQ(record.sample_count(), 600'000u);
  ASSERT_EQ(record.segments.size(), 6u);
  EXPECT_EQ(record.segments[5].end - record.segments[5].begin, 100'000u);
  EXPECT_DOUBLE_EQ(record.readouts[0].values.back(), -15.912345678e-3);
}

}  // namespace
}  // namespace gyrolab::records
