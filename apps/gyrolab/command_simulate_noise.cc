// gyrolab simulate-noise --output FILE --rate-hz F --samples N [--seed S]
//     [--instrument gyro|accel] [--data KIND] [--units U] [--format text|f64|hdf5] [--json]
//   gyro:  [--arw DEG_PER_SQRT_H] [--rrw DEG_PER_H_PER_SQRT_H]
//   accel: [--vrw M_PER_S_PER_SQRT_H] [--acceleration-random-walk M_PER_S_PER_H1.5 |
//           --acceleration-random-walk-ug UG_PER_SQRT_H]
//   both (unit by instrument, gyro | accel): [--bias-instability DEG_PER_H | UG]
//          [--quantization ARCSEC | M_PER_S] [--ramp DEG_PER_H_PER_H | UG_PER_S]
//          [--markov-sigma DEG_PER_H | UG --markov-time S]
//          [--sinusoid-amplitude DEG_PER_H | UG --sinusoid-frequency HZ] [--bias DEG_PER_H | UG]
// Writes a synthetic gyro (angular rate or angle increments) or accelerometer (specific force
// or velocity increments) record whose every noise term has a known coefficient (IEEE Std 952
// Annex C; IEEE Std 1293 for accelerometers), for round-trip tests of `gyrolab allan --fit`.
// Every coefficient enters through gyrolab/core/units.h; the simulation is SI (rad/s, m/s²).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "commands.h"
#include "gyrolab/blocks/noise/rate_noise.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/unit_names.h"
#include "gyrolab/core/units.h"
#include "gyrolab/io/atomic_file.h"
#include "gyrolab/io/hdf5_series.h"
#include "gyrolab/io/json_output.h"
#include "output.h"
#include "progress.h"

namespace gyrolab::cli {
namespace {

namespace u = gyrolab::units;

struct SimulateCli {
  std::string output, format = "text", instrument = "gyro", data, units;
  double rate_hz = 0;
  std::size_t samples = 0;
  std::int64_t seed = 1;
  // Gyro-only, accelerometer-only, then shared terms (unit by instrument).
  double arw = 0, rrw = 0;
  double vrw = 0, accel_random_walk = 0, accel_random_walk_ug = 0;
  double bias_instability = 0, quantization = 0, ramp = 0, bias = 0;
  double markov_sigma = 0, markov_time = 0, sinusoid_amplitude = 0, sinusoid_frequency = 0;
  bool json = false;
  std::vector<CLI::Option*> gyro_only, accel_only;
  CLI::Option* accel_random_walk_option = nullptr;
  CLI::Option* accel_random_walk_ug_option = nullptr;
};

// "rate_deg_per_h", "specific_force_m_per_s2": the text column and HDF5 dataset name.
std::string ColumnName(const std::string& data, const std::string& unit) {
  std::string name;
  for (char c : data) name += c == '-' ? '_' : c;
  name += '_';
  for (char c : unit) {
    if (c == '/') {
      name += "_per_";
    } else if (c != '^') {
      name += c;
    }
  }
  return name;
}

Figure Injected(std::string name, double value, std::string unit) {
  return {std::move(name), value, std::move(unit), std::nan(""), value, "injected"};
}

int RunSimulateNoise(const SimulateCli& o) {
  if (!(o.rate_hz > 0) || !std::isfinite(o.rate_hz)) {
    throw InputError("--rate-hz must be a positive number of Hz");
  }
  if (o.samples < 2 || o.samples > 2'000'000'000) {
    throw InputError("--samples must be between 2 and 2e9");
  }
  const bool gyro = o.instrument == "gyro";
  for (const CLI::Option* option : gyro ? o.accel_only : o.gyro_only) {
    if (option->count() == 0) continue;
    throw InputError(
        gyro ? option->get_name() +
                   " is an accelerometer term: add --instrument accel (a gyro takes --arw "
                   "deg/√h and --rrw deg/h/√h)"
             : option->get_name() +
                   " is a gyro term: an accelerometer (--instrument accel) takes --vrw "
                   "(velocity random walk, m/s/√h) and --acceleration-random-walk (m/s/h^1.5) "
                   "or --acceleration-random-walk-ug (µg/√h)");
  }
  if (o.accel_random_walk_option->count() > 0 && o.accel_random_walk_ug_option->count() > 0) {
    throw InputError(
        "give the acceleration random walk once: --acceleration-random-walk (m/s/h^1.5) or "
        "--acceleration-random-walk-ug (µg/√h)");
  }
  const std::pair<const char*, double> coefficients[] = {
      {"--arw", o.arw},
      {"--rrw", o.rrw},
      {"--vrw", o.vrw},
      {"--acceleration-random-walk", o.accel_random_walk},
      {"--acceleration-random-walk-ug", o.accel_random_walk_ug},
      {"--bias-instability", o.bias_instability},
      {"--quantization", o.quantization},
      {"--ramp", o.ramp},
      {"--markov-sigma", o.markov_sigma},
      {"--markov-time", o.markov_time},
      {"--sinusoid-amplitude", o.sinusoid_amplitude},
      {"--sinusoid-frequency", o.sinusoid_frequency}};
  for (const auto& [name, value] : coefficients) {
    if (!(value >= 0) || !std::isfinite(value)) {
      throw InputError(
          fmt::format("{} {}: noise coefficients must be finite and >= 0", name, value));
    }
  }
  if ((o.markov_sigma > 0) != (o.markov_time > 0)) {
    throw InputError("a Gauss-Markov term needs both --markov-sigma and --markov-time");
  }
  if ((o.sinusoid_amplitude > 0) != (o.sinusoid_frequency > 0)) {
    throw InputError("a sinusoid needs both --sinusoid-amplitude and --sinusoid-frequency");
  }
  // What the record holds and in which unit.
  const std::string data = !o.data.empty() ? o.data : gyro ? "rate" : "specific-force";
  const bool increments = data == "increment" || data == "velocity-increment";
  if (gyro ? (data != "rate" && data != "increment")
           : (data != "specific-force" && data != "velocity-increment")) {
    throw InputError("--data " + data + ": " +
                     (gyro ? "a gyro (--instrument gyro) writes rate or increment"
                           : "an accelerometer (--instrument accel) writes specific-force or "
                             "velocity-increment"));
  }
  const u::UnitQuantity quantity =
      gyro ? (increments ? u::UnitQuantity::kAngle : u::UnitQuantity::kAngularRate)
           : (increments ? u::UnitQuantity::kVelocity : u::UnitQuantity::kAcceleration);
  const std::string unit_name = !o.units.empty() ? o.units
                                : gyro           ? (increments ? "arcsec" : "deg/h")
                                                 : (increments ? "m/s" : "m/s2");
  const auto unit = u::FindUnit(unit_name);
  if (!unit || unit->quantity != quantity) {
    throw InputError(fmt::format("--units {}: {}; --data {} takes one of: {}", unit_name,
                                 unit ? "measures another quantity" : "unknown unit", data,
                                 fmt::join(u::UnitNames(quantity), ", ")));
  }

  // Coefficients in SI of the rate unit (rad/s or m/s², see noise_model.h), and the injected
  // figures in the units `gyrolab allan --fit` reports them in.
  NoiseSpec spec;
  Figures figures;
  double bias_si = 0.0;
  if (gyro) {
    spec.angle_random_walk = (o.arw * u::deg_per_sqrt_h).si();
    spec.bias_instability = (o.bias_instability * u::deg_per_h).si();
    spec.rate_random_walk = (o.rrw * u::deg_per_h_per_sqrt_h).si();
    spec.quantization = (o.quantization * u::arcsec).si();
    spec.rate_ramp = (o.ramp * u::deg_per_h_per_h).si();
    bias_si = (o.bias * u::deg_per_h).si();
    figures = {Injected("angle_random_walk", o.arw, "deg/sqrt(h)"),
               Injected("bias_instability", o.bias_instability, "deg/h"),
               Injected("rate_random_walk", o.rrw, "deg/h/sqrt(h)"),
               Injected("quantization", o.quantization, "arcsec"),
               Injected("rate_ramp", o.ramp, "deg/h/h")};
  } else {
    const auto walk = o.accel_random_walk_ug_option->count() > 0
                          ? o.accel_random_walk_ug * u::ug_per_sqrt_h
                          : o.accel_random_walk * u::m_per_s_per_h_per_sqrt_h;
    spec.angle_random_walk = (o.vrw * u::m_per_s_per_sqrt_h).si();
    spec.bias_instability = (o.bias_instability * u::ug).si();
    spec.rate_random_walk = walk.si();
    spec.quantization = (o.quantization * u::m_per_s).si();
    spec.rate_ramp = (o.ramp * u::ug_per_s).si();
    bias_si = (o.bias * u::ug).si();
    figures = {
        Injected("velocity_random_walk", o.vrw, "m/s/sqrt(h)"),
        Injected("bias_instability", o.bias_instability, "ug"),
        Injected("acceleration_random_walk", walk.in(u::m_per_s_per_h_per_sqrt_h), "m/s/sqrt(h)/h"),
        Injected("quantization", o.quantization, "m/s"),
        Injected("acceleration_ramp", o.ramp, "ug/s")};
  }
  // σ and amplitudes: deg/h (gyro) or µg (accelerometer), as SI per unit.
  const double amplitude_unit = gyro ? u::deg_per_h.si() : u::ug.si();
  const std::string amplitude_name = gyro ? "deg/h" : "ug";
  if (o.markov_sigma > 0) {
    spec.gauss_markov.push_back({o.markov_sigma * amplitude_unit, o.markov_time});
    figures.push_back(Injected("markov_sigma", o.markov_sigma, amplitude_name));
    figures.push_back(Injected("markov_correlation_time", o.markov_time, "s"));
  }
  if (o.sinusoid_amplitude > 0) {
    spec.sinusoids.push_back({o.sinusoid_amplitude * amplitude_unit, o.sinusoid_frequency});
    figures.push_back(Injected("sinusoid_amplitude", o.sinusoid_amplitude, amplitude_name));
    figures.push_back(Injected("sinusoid_frequency", o.sinusoid_frequency, "Hz"));
  }
  if (o.bias != 0) figures.push_back(Injected("bias", o.bias, amplitude_name));
  if (!std::isfinite(bias_si)) throw InputError("--bias must be a finite number");
  try {
    spec.Validate();
  } catch (const ParameterError& e) {
    throw InputError(std::string("noise coefficients: ") + e.what());
  }

  const double dt = 1.0 / o.rate_hz;
  Progress progress("simulate-noise");  // on a terminal only
  progress.Show(fmt::format("simulating {} samples", o.samples));
  std::vector<double> samples =
      blocks::SimulateRateNoise(spec, o.samples, dt, static_cast<std::uint64_t>(o.seed));
  // SI rate → the declared unit (rate: y/unit; increment: y Δt/unit).
  const double factor = (increments ? dt : 1.0) / unit->si;
  for (double& y : samples) y = (y + bias_si) * factor;

  const std::string column = ColumnName(data, unit_name);
  progress.Show("writing " + o.output);
  if (o.format == "hdf5") {
    const std::string temporary = o.output + ".tmp-hdf5";
    io::WriteHdf5Series(temporary, "/" + column, samples);
    if (std::rename(temporary.c_str(), o.output.c_str()) != 0) {
      std::remove(temporary.c_str());
      throw InputError(o.output + ": cannot write the file");
    }
  } else if (o.format == "f64") {
    std::string bytes(samples.size() * sizeof(double), '\0');
    std::memcpy(bytes.data(), samples.data(), bytes.size());
    io::WriteFileAtomically(o.output, bytes);
  } else {
    std::vector<std::string> terms;
    for (const Figure& f : figures)
      terms.push_back(fmt::format("{} = {} {}", f.name, f.value, f.unit));
    std::string text = fmt::format("# gyrolab simulate-noise: {}, seed {}, {} Hz; {}\ntime_s,{}\n",
                                   gyro ? "gyro" : "accelerometer", o.seed, o.rate_hz,
                                   fmt::join(terms, ", "), column);
    text.reserve(text.size() + samples.size() * 28);
    for (std::size_t k = 0; k < samples.size(); ++k) {
      text += fmt::format("{},{}\n", static_cast<double>(k) * dt, samples[k]);
    }
    io::WriteFileAtomically(o.output, text);
  }
  progress.Clear();
  if (o.json) {
    nlohmann::json doc = io::ResultDocument("simulate-noise", figures);
    doc["output"] = o.output;
    doc["samples"] = o.samples;
    doc["instrument"] = gyro ? "gyro" : "accel";
    doc["data"] = data;
    doc["units"] = unit_name;
    doc["column"] = column;
    PrintJson(doc);
  } else {
    std::cout << fmt::format("wrote {} samples of {} ({}) at {} Hz to {}\n", o.samples, data,
                             unit_name, o.rate_hz, o.output);
  }
  return 0;
}

}  // namespace

Action AddSimulateNoiseCommand(CLI::App& app) {
  auto o = std::make_shared<SimulateCli>();
  auto* cmd = app.add_subcommand(
      "simulate-noise",
      "Write a synthetic gyro or accelerometer record with known noise coefficients (IEEE Std "
      "952 / 1293 terms)");
  cmd->add_option("--output", o->output, "file to write")->required();
  cmd->add_option("--format", o->format,
                  "text (default: time_s and one column named from --data and --units, e.g. "
                  "rate_deg_per_h), f64 or hdf5 (dataset /<column>)")
      ->check(CLI::IsMember({"text", "f64", "hdf5"}));
  cmd->add_option("--rate-hz", o->rate_hz, "sample rate, Hz")->required();
  cmd->add_option("--samples", o->samples, "number of samples")->required();
  cmd->add_option("--seed", o->seed, "random seed >= 0")
      ->check(CLI::Range(std::int64_t{0}, std::numeric_limits<std::int64_t>::max()));
  cmd->add_option("--instrument", o->instrument,
                  "gyro (default) or accel; sets the units of the shared terms")
      ->check(CLI::IsMember({"gyro", "accel"}));
  cmd->add_option("--data", o->data,
                  "what to write: gyro rate (default) or increment; accel specific-force "
                  "(default) or velocity-increment");
  cmd->add_option("--units", o->units,
                  "unit of the written samples: deg/h (default), rad/s, …; increment arcsec; "
                  "specific-force m/s2 (default), g, mg, ug; velocity-increment m/s, ft/s");
  o->gyro_only.push_back(cmd->add_option("--arw", o->arw, "gyro: angle random walk N, deg/√h"));
  o->gyro_only.push_back(cmd->add_option("--rrw", o->rrw, "gyro: rate random walk K, deg/h/√h"));
  o->accel_only.push_back(
      cmd->add_option("--vrw", o->vrw, "accel: velocity random walk N, m/s/√h"));
  o->accel_random_walk_option =
      cmd->add_option("--acceleration-random-walk", o->accel_random_walk,
                      "accel: acceleration random walk K, m/s/h^1.5 (= m/s/√h per hour)");
  o->accel_random_walk_ug_option =
      cmd->add_option("--acceleration-random-walk-ug", o->accel_random_walk_ug,
                      "accel: acceleration random walk K, µg/√h");
  o->accel_only.push_back(o->accel_random_walk_option);
  o->accel_only.push_back(o->accel_random_walk_ug_option);
  cmd->add_option("--bias-instability", o->bias_instability,
                  "bias instability B: gyro deg/h, accel µg");
  cmd->add_option("--quantization", o->quantization,
                  "quantization Q: gyro angle, arcsec; accel velocity, m/s");
  cmd->add_option("--ramp", o->ramp, "ramp R: gyro deg/h/h, accel µg/s");
  cmd->add_option("--markov-sigma", o->markov_sigma, "Gauss-Markov σ: gyro deg/h, accel µg");
  cmd->add_option("--markov-time", o->markov_time, "Gauss-Markov correlation time, s");
  cmd->add_option("--sinusoid-amplitude", o->sinusoid_amplitude,
                  "sinusoid amplitude: gyro deg/h, accel µg");
  cmd->add_option("--sinusoid-frequency", o->sinusoid_frequency, "sinusoid frequency, Hz");
  cmd->add_option("--bias", o->bias, "constant bias: gyro deg/h, accel µg");
  cmd->add_flag("--json", o->json, "print the injected coefficients as JSON figures");
  return [o]() { return RunSimulateNoise(*o); };
}

}  // namespace gyrolab::cli
