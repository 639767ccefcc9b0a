#include "gyrolab/jobs/gyro/six_position_scenario.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/io/atomic_file.h"
#include "gyrolab/io/json_output.h"

namespace gyrolab::jobs {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseSixPositionScenario(text, "s.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SixPositionScenario, TheShippedScenarioIsTheBuiltInMainJob) {
  const auto file = LoadSixPositionScenario(std::string(GYROLAB_SOURCE_DIR) +
                                            "/scenarios/six_position_rate.toml");
  const auto builtin = DefaultSixPositionScenario();
  const auto& a = file.gyro;
  const auto& b = builtin.gyro;
  // Keys in engineering units go through one conversion each: equal to rounding.
  auto same = [](double x, double y) { return std::fabs(x - y) <= 1e-12 * std::fabs(y); };
  EXPECT_TRUE(same(a.AngularMomentum(), b.AngularMomentum()));
  EXPECT_TRUE(same(a.float_inertia, b.float_inertia));
  EXPECT_TRUE(same(a.float_damping, b.float_damping));
  EXPECT_TRUE(same(a.fixed_drift, b.fixed_drift));
  EXPECT_TRUE(same(a.mass_unbalance_ia, b.mass_unbalance_ia));
  EXPECT_TRUE(same(a.mass_unbalance_sa, b.mass_unbalance_sa));
  EXPECT_TRUE(same(a.angle_random_walk, b.angle_random_walk));
  EXPECT_TRUE(same(a.torquer_scale_factor, b.torquer_scale_factor));
  EXPECT_TRUE(same(a.amplifier_gain, b.amplifier_gain));
  EXPECT_TRUE(same(file.stand.site.latitude_rad, builtin.stand.site.latitude_rad));
  EXPECT_EQ(file.procedure.record_s, builtin.procedure.record_s);
  EXPECT_EQ(file.simulator.step_ns, builtin.simulator.step_ns);
  EXPECT_EQ(file.seed, builtin.seed);
}

TEST(SixPositionScenario, UnknownKeyIsAnErrorNamingFileLineAndKey) {
  const std::string e = ErrorOf(
      "[gyro]\npreset = \"navigation-grade-floated\"\n"
      "drift_bias_deg_per_hr = 0.01\n");
  EXPECT_NE(e.find("s.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("gyro.drift_bias_deg_per_hr"), std::string::npos) << e;
  EXPECT_NE(ErrorOf("[gyroscope]\n").find("s.toml:1:"), std::string::npos);
}

TEST(SixPositionScenario, WrongTypesAndRangesAreErrorsAtTheirKey) {
  EXPECT_NE(ErrorOf("[site]\nlatitude_deg = \"north\"\n").find("s.toml:2:"), std::string::npos);
  EXPECT_NE(ErrorOf("[gyro]\nfloat_inertia_g_cm2 = 0\n").find("float_inertia_g_cm2: must be > 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[site]\nlatitude_deg = 91\n").find("latitude"), std::string::npos);
  EXPECT_NE(ErrorOf("[scenario]\nseed = -1\n").find("seed"), std::string::npos);
  EXPECT_NE(ErrorOf("[simulation]\nintegrator = \"euler\"\n").find("integrator"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[gyro]\nfixed_drift_deg_per_h = nan\n").find("finite"), std::string::npos);
  EXPECT_NE(ErrorOf("[site\n").find("TOML syntax"), std::string::npos);
}

TEST(SixPositionScenario, KeysInEngineeringUnitsLandInSi) {
  const auto s = ParseSixPositionScenario(
      "[gyro]\nfixed_drift_deg_per_h = 1.0\nmass_unbalance_ia_deg_per_h_per_g = 1.0\n"
      "float_inertia_g_cm2 = 1000\ncharacteristic_time_ms = 4\n",
      "s.toml");
  const double deg_per_h = units::kRadiansPerDegree / 3600.0;  // closed form of 1 °/h in rad/s
  EXPECT_NEAR(s.gyro.fixed_drift, deg_per_h, 1e-20);
  EXPECT_NEAR(s.gyro.mass_unbalance_ia, deg_per_h / 9.80665, 1e-20);
  EXPECT_NEAR(s.gyro.float_inertia, 1e-4, 1e-18);  // 1000 g·cm² = 1e-4 kg·m²
  EXPECT_NEAR(s.gyro.float_damping, 1e-4 / 4e-3, 1e-15);
}

TEST(AtomicFile, WritesWholeFilesAndLeavesNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / "gyrolab_atomic_test";
  std::filesystem::remove_all(dir);
  io::EnsureDirectory(dir.string());
  const std::string path = (dir / "result.json").string();
  io::WriteFileAtomically(path, "{\"a\": 1}\n");
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "{\"a\": 1}\n");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);
  EXPECT_THROW(io::WriteFileAtomically((dir / "missing" / "x.json").string(), "x"), InputError);
  std::filesystem::remove_all(dir);
}

TEST(JsonOutput, FiguresCarryNameValueUnitUncertaintyAndTruth) {
  Figures figures = {{"K", 0.6, "deg/h/mA", 1e-4, 0.6, "scale factor"},
                     {"earth_rate_azimuth", 9.8, "deg/h", std::nan(""), {}, ""}};
  const auto doc = io::ResultDocument("run", figures);
  EXPECT_EQ(doc["command"], "run");
  EXPECT_TRUE(doc.contains("gyrolab"));
  EXPECT_EQ(doc["figures"][0]["name"], "K");
  EXPECT_EQ(doc["figures"][0]["unit"], "deg/h/mA");
  EXPECT_DOUBLE_EQ(doc["figures"][0]["truth"].get<double>(), 0.6);
  EXPECT_TRUE(doc["figures"][1]["uncertainty"].is_null());
  EXPECT_FALSE(doc["figures"][1].contains("truth"));
}

}  // namespace
}  // namespace gyrolab::jobs
