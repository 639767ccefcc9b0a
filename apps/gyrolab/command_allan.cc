// gyrolab allan --input FILE --data KIND --units U [--rate-hz F] [--taus GRID]
//               [--stats oadev,mdev,…] [--confidence 0.683] [--mtot-edf sp1065|stable32]
//               [--json] [--out DIR]
//               [--fit [--fit-terms q,n,b,k,r,gm,sin] [--fit-markov-time S]
//                [--fit-sinusoid-frequency HZ] [--fit-selection lr|significance|bic|none]]
//               [--stream] [--memory-limit SIZE] [--scratch-dir DIR] [--chunk-size SIZE]
// The Allan-variance family (NIST SP 1065) with χ² confidence intervals from Greenhall's
// equivalent degrees of freedom and the identified power-law noise at each τ. A file whose
// in-memory analysis would exceed --memory-limit (or any file with --stream) is streamed into
// scratch files (io/streamed_input.h): bounded memory, the same results bit for bit.
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <span>
#include <sstream>

#include <fmt/format.h>

#include "commands.h"
#include "gyrolab/core/error.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/reduction/series/allan/confidence.h"
#include "gyrolab/reduction/series/allan/deviations.h"
#include "gyrolab/reduction/series/allan/noise_id.h"
#include "gyrolab/reduction/series/allan/tau_grid.h"
#include "gyrolab/reduction/series/noise/noise_fit.h"
#include "output.h"
#include "series_options.h"

namespace gyrolab::cli {
namespace {

namespace a = gyrolab::reduction::allan;

struct AllanCli {
  SeriesCli series;
  StreamCli stream;
  std::string taus = "octave";
  std::vector<std::string> stats = {"oadev"};
  double confidence = 0.683;
  std::string mtot_edf = "sp1065";  // EDF convention of MTOTDEV/TTOTDEV (confidence.h)
  std::string out;
  bool json = false;
  bool fit = false;
  std::vector<std::string> fit_terms;  // empty: q, n, b, k, r
  double fit_markov_time_s = 0.0;      // > 0: fixed T_c, else searched
  double fit_sinusoid_hz = 0.0;        // > 0: fixed f0, else searched
  std::string fit_selection = "lr";
};

// --fit-terms keys: the IEEE 952 letters, the library's term keys, and the common
// abbreviations (gyro and accelerometer).
std::optional<reduction::noise::NoiseTerm> ParseNoiseTerm(const std::string& key) {
  using reduction::noise::NoiseTerm;
  const std::pair<const char*, NoiseTerm> names[] = {
      {"q", NoiseTerm::kQuantization},
      {"quantization", NoiseTerm::kQuantization},
      {"n", NoiseTerm::kAngleRandomWalk},
      {"arw", NoiseTerm::kAngleRandomWalk},
      {"vrw", NoiseTerm::kAngleRandomWalk},
      {"angle_random_walk", NoiseTerm::kAngleRandomWalk},
      {"velocity_random_walk", NoiseTerm::kAngleRandomWalk},
      {"b", NoiseTerm::kBiasInstability},
      {"bias_instability", NoiseTerm::kBiasInstability},
      {"k", NoiseTerm::kRateRandomWalk},
      {"rrw", NoiseTerm::kRateRandomWalk},
      {"rate_random_walk", NoiseTerm::kRateRandomWalk},
      {"acceleration_random_walk", NoiseTerm::kRateRandomWalk},
      {"r", NoiseTerm::kRateRamp},
      {"ramp", NoiseTerm::kRateRamp},
      {"rate_ramp", NoiseTerm::kRateRamp},
      {"acceleration_ramp", NoiseTerm::kRateRamp},
      {"gm", NoiseTerm::kGaussMarkov},
      {"markov", NoiseTerm::kGaussMarkov},
      {"gauss_markov", NoiseTerm::kGaussMarkov},
      {"sin", NoiseTerm::kSinusoid},
      {"sinusoid", NoiseTerm::kSinusoid}};
  for (const auto& [name, term] : names) {
    if (key == name) return term;
  }
  return std::nullopt;
}

// The fit options of the command line; throws InputError for an unknown or repeated term, a
// fixed shape without its term, or a negative shape.
reduction::noise::NoiseFitOptions FitOptions(const AllanCli& o) {
  using reduction::noise::NoiseTerm;
  reduction::noise::NoiseFitOptions options;
  if (!o.fit_terms.empty()) {
    options.terms.clear();
    for (const auto& key : o.fit_terms) {
      const auto term = ParseNoiseTerm(key);
      if (!term) {
        throw InputError("--fit-terms: unknown noise term '" + key +
                         "'; use q (quantization), n (angle/velocity random walk), b (bias "
                         "instability), k (rate/acceleration random walk), r (ramp), gm "
                         "(Gauss-Markov), sin (sinusoid)");
      }
      if (std::find(options.terms.begin(), options.terms.end(), *term) != options.terms.end()) {
        throw InputError("--fit-terms: '" + key + "' names the " +
                         std::string(reduction::noise::NoiseTermKey(*term)) +
                         " term a second time; list each term once");
      }
      options.terms.push_back(*term);
    }
  }
  auto has = [&](NoiseTerm t) {
    return std::find(options.terms.begin(), options.terms.end(), t) != options.terms.end();
  };
  if (!(o.fit_markov_time_s >= 0) || !std::isfinite(o.fit_markov_time_s)) {
    throw InputError("--fit-markov-time must be a positive number of seconds");
  }
  if (!(o.fit_sinusoid_hz >= 0) || !std::isfinite(o.fit_sinusoid_hz)) {
    throw InputError("--fit-sinusoid-frequency must be a positive number of Hz");
  }
  if (o.fit_markov_time_s > 0 && !has(NoiseTerm::kGaussMarkov)) {
    throw InputError("--fit-markov-time fixes the Gauss-Markov term: add gm to --fit-terms");
  }
  if (o.fit_sinusoid_hz > 0 && !has(NoiseTerm::kSinusoid)) {
    throw InputError("--fit-sinusoid-frequency fixes the sinusoid: add sin to --fit-terms");
  }
  options.markov_correlation_time_s = o.fit_markov_time_s;
  options.sinusoid_frequency_hz = o.fit_sinusoid_hz;
  options.selection = o.fit_selection == "none"  ? reduction::noise::SelectionRule::kNone
                      : o.fit_selection == "bic" ? reduction::noise::SelectionRule::kBic
                      : o.fit_selection == "significance"
                          ? reduction::noise::SelectionRule::kSignificance
                          : reduction::noise::SelectionRule::kLikelihoodRatio;
  return options;
}

// The record as the statistics see it, from the in-memory or the streamed path.
struct AllanRecord {
  std::optional<io::AnalysisInput> memory;
  std::optional<io::StreamedInput> streamed;
  std::span<const double> phase;
  double tau0_s = 0;
  io::DataKind kind = io::DataKind::kRate;
  units::NamedUnit output_unit, integrated_unit;
  std::vector<std::string> notes;
  ArrayStorage storage;  // of the prefix sums: the scratch directory when streamed
};

void LoadRecord(const AllanCli& o, AllanRecord& r) {
  const std::string& path = o.series.inputs.front();
  auto take = [&r](const auto& in) {
    r.tau0_s = in.tau0_s;
    r.kind = in.kind;
    r.output_unit = in.output_unit;
    r.integrated_unit = in.integrated_unit;
    r.notes = in.notes;
  };
  if (ShouldStream(o.stream, o.series, path)) {
    const auto& in = r.streamed.emplace(io::StreamAnalysisInput(
        path, ReadOptionsOf(o.series), AnalysisOptionsOf(o.series), StreamOptionsOf(o.stream)));
    take(in);
    r.phase = in.phase();
    r.storage = in.storage;
  } else {
    const auto& in = r.memory.emplace(LoadAnalysisInput(o.series, path));
    take(in);
    r.phase = in.phase;
  }
}

// IEEE Std 952 Annex C noise terms fitted jointly to the overlapping Allan variance of the
// record on an octave grid, and the classic slope read-off beside them ("readoff_…").
Figures FitNoise(const a::PhaseSeries& series, io::DataKind kind,
                 const reduction::noise::NoiseFitOptions& options, nlohmann::json& fit_json,
                 std::vector<std::string>& notes) {
  if (kind == io::DataKind::kPhase || kind == io::DataKind::kFrequency) {
    throw InputError(
        "--fit identifies inertial noise terms: use it with gyro or accelerometer "
        "data (--data rate, angle, increment, specific-force, velocity-increment)");
  }
  const auto m = a::AveragingFactors(a::TauGrid::kOctave, a::Statistic::kOadev, series.size());
  const std::vector<a::AllanRequest> request = {{a::Statistic::kOadev, m}};
  const auto points = series.Compute(request).front();
  reduction::noise::AllanVarianceCurve curve;
  for (const auto& p : points) {
    curve.tau_s.push_back(p.tau_s);
    curve.avar.push_back(p.deviation * p.deviation);
  }
  curve.sample_count = series.size() - 1;
  curve.sample_period_s = series.tau0_s();
  const bool gyro = io::IsGyro(kind);
  const auto fit = reduction::noise::FitNoiseModel(curve, options);
  Figures figures = fit.ToFigures(gyro);
  std::vector<std::string> requested, dropped;
  for (const auto term : options.terms) {
    requested.emplace_back(reduction::noise::NoiseTermKey(term));
  }
  for (const auto term : fit.dropped) dropped.emplace_back(reduction::noise::NoiseTermKey(term));
  fit_json = {{"terms", requested},
              {"dropped", dropped},
              {"selection", options.selection == reduction::noise::SelectionRule::kNone  ? "none"
                            : options.selection == reduction::noise::SelectionRule::kBic ? "bic"
                            : options.selection == reduction::noise::SelectionRule::kSignificance
                                ? "significance"
                                : "lr"},
              {"instrument", gyro ? "gyro" : "accelerometer"},
              {"chi2_per_dof", fit.chi2_per_dof},
              {"generalized_chi2_per_dof", fit.generalized_chi2_per_dof},
              {"dof", fit.dof}};
  figures.push_back(
      {"fit_chi2_per_dof", fit.chi2_per_dof, "1", std::nan(""), {}, "goodness of the joint fit"});
  for (const auto& flag : fit.quality_flags) notes.push_back("noise fit: " + flag);
  const auto readoff = reduction::noise::ReadOffSlopes(curve);
  for (Figure f : readoff.ToFigures(gyro)) {
    f.name = "readoff_" + f.name;
    f.description = "classic slope read-off (IEEE 952 C.1); " + f.description;
    figures.push_back(f);
  }
  return figures;
}

// The τ grid option: octave, decade, all, N-per-decade, or a comma list of τ in seconds.
a::TauSelection SelectGrid(const std::string& taus, a::Statistic statistic, std::size_t n,
                           double tau0) {
  if (taus == "octave") return {a::AveragingFactors(a::TauGrid::kOctave, statistic, n), {}};
  if (taus == "decade") return {a::AveragingFactors(a::TauGrid::kDecade, statistic, n), {}};
  if (taus == "all") {
    if (n > a::kMaxAllTauPhasePoints) {
      throw InputError(
          fmt::format("--taus all on {} points is O(N²); use octave, decade or "
                      "N-per-decade, or cut the record below {} points",
                      n, a::kMaxAllTauPhasePoints));
    }
    return {a::AveragingFactors(a::TauGrid::kAll, statistic, n), {}};
  }
  const auto suffix = taus.find("-per-decade");
  if (suffix != std::string::npos) {
    int per = 0;
    try {
      per = std::stoi(taus.substr(0, suffix));
    } catch (const std::exception&) {
    }
    if (per < 1 || per > 1000) {
      throw InputError("--taus " + taus + ": use N-per-decade with N from 1 to 1000");
    }
    return {a::AveragingFactors(a::TauGrid::kPerDecade, statistic, n, per), {}};
  }
  std::vector<double> list;
  std::stringstream in(taus);
  std::string cell;
  while (std::getline(in, cell, ',')) {
    try {
      std::size_t used = 0;
      list.push_back(std::stod(cell, &used));
      if (used != cell.size() || !(list.back() > 0)) throw std::invalid_argument(cell);
    } catch (const std::exception&) {
      throw InputError("--taus: '" + cell +
                       "' is not a positive τ in seconds (or use octave, "
                       "decade, all, N-per-decade)");
    }
  }
  return a::SelectTaus(statistic, n, tau0, list);
}

int RunAllan(const AllanCli& o) {
  if (!(o.confidence > 0 && o.confidence < 1)) {
    throw InputError("--confidence must be between 0 and 1 (e.g. 0.683)");
  }
  std::vector<a::Statistic> statistics;
  for (const auto& key : o.stats) {
    const auto s = a::ParseStatistic(key);
    if (!s) {
      throw InputError("--stats: unknown statistic '" + key +
                       "'; use adev, oadev, mdev, tdev, "
                       "hdev, ohdev, totdev, mtotdev, ttotdev, htotdev, theo1");
    }
    statistics.push_back(*s);
  }
  const reduction::noise::NoiseFitOptions fit_options = FitOptions(o);
  const bool progress = isatty(STDERR_FILENO) != 0;
  if (progress) std::cerr << "gyrolab allan: reading …\r" << std::flush;
  AllanRecord in;
  LoadRecord(o, in);
  std::vector<std::string> notes = in.notes;
  const std::size_t n = in.phase.size();
  const a::PhaseSeries series(in.phase, in.tau0_s, in.storage);
  std::vector<a::AllanRequest> requests;
  for (const auto statistic : statistics) {
    a::TauSelection selection = SelectGrid(o.taus, statistic, n, in.tau0_s);
    for (int m : selection.dropped) {
      notes.push_back(fmt::format("{}: τ = {:g} s dropped: beyond what {} points allow",
                                  a::StatisticKey(statistic), m * in.tau0_s, n));
    }
    if (selection.m.empty()) {
      throw InputError(
          fmt::format("{}: no τ of the grid fits {} points; the record is too short "
                      "for {}",
                      o.series.inputs.front(), n, a::StatisticKey(statistic)));
    }
    requests.push_back({statistic, selection.m});
  }
  if (progress) std::cerr << "gyrolab allan: " << n << " points, computing …\r" << std::flush;
  const auto results = series.Compute(requests);
  if (progress) std::cerr << std::string(60, ' ') << '\r' << std::flush;

  const a::MtotEdf mtot_edf =
      o.mtot_edf == "stable32" ? a::MtotEdf::kStable32 : a::MtotEdf::kSp1065;
  nlohmann::json statistics_json = nlohmann::json::object();
  std::string table;
  for (std::size_t r = 0; r < requests.size(); ++r) {
    const a::Statistic statistic = requests[r].statistic;
    const bool in_phase_unit =
        statistic == a::Statistic::kTdev || statistic == a::Statistic::kTtotdev;
    const double unit = in_phase_unit ? in.integrated_unit.si : in.output_unit.si;
    const std::string unit_name(in_phase_unit ? in.integrated_unit.name : in.output_unit.name);
    nlohmann::json j;
    std::vector<double> tau, dev, lower, upper, edf_list;
    std::vector<std::int64_t> terms;
    std::vector<int> alphas;
    table += fmt::format("\n{} ({})\n{:>14} {:>14} {:>14} {:>14} {:>10} {:>6}\n",
                         a::StatisticKey(statistic), unit_name, "tau_s", "deviation", "lower",
                         "upper", "terms", "alpha");
    for (const auto& p : results[r]) {
      const auto noise = a::IdentifyNoise(in.phase, p.m, statistic);
      const double edf = a::EquivalentDegreesOfFreedom(statistic, noise.alpha, p.m, n, mtot_edf);
      const a::Interval ci = a::ChiSquareInterval(p.deviation, edf, o.confidence);
      tau.push_back(p.tau_s);
      dev.push_back(p.deviation / unit);
      lower.push_back(ci.lower / unit);
      upper.push_back(ci.upper / unit);
      terms.push_back(p.terms);
      alphas.push_back(noise.alpha);
      edf_list.push_back(edf);
      table += fmt::format("{:14.6g} {:14.6g} {:14.6g} {:14.6g} {:10d} {:6d}\n", p.tau_s,
                           dev.back(), lower.back(), upper.back(), p.terms, noise.alpha);
    }
    j["tau_s"] = tau;
    j["deviation"] = dev;
    j["lower"] = lower;
    j["upper"] = upper;
    j["terms"] = terms;
    j["noise_alpha"] = alphas;
    j["edf"] = edf_list;
    j["unit"] = unit_name;
    statistics_json[std::string(a::StatisticKey(statistic))] = j;
  }
  Figures figures;
  nlohmann::json fit_json;
  if (o.fit) figures = FitNoise(series, in.kind, fit_options, fit_json, notes);
  nlohmann::json doc = io::ResultDocument("allan", figures);
  if (o.fit) doc["fit"] = fit_json;
  doc["statistics"] = statistics_json;
  doc["confidence"] = o.confidence;
  doc["mtot_edf"] = o.mtot_edf;
  doc["points"] = n;
  doc["tau0_s"] = in.tau0_s;
  doc["streamed"] = in.streamed.has_value();
  doc["notes"] = notes;
  std::string text = fmt::format("{} points{}, τ0 = {:g} s, confidence {:g} (χ², Greenhall EDF)\n",
                                 n, in.streamed ? " (streamed)" : "", in.tau0_s, o.confidence) +
                     table;
  if (!figures.empty()) {
    text += "\nnoise terms (IEEE Std 952 Annex C)\n" + io::FiguresTable(figures);
  }
  return Emit(o.out, o.json, doc, text + NoteLines(notes));
}

}  // namespace

Action AddAllanCommand(CLI::App& app) {
  auto o = std::make_shared<AllanCli>();
  auto* cmd = app.add_subcommand(
      "allan", "Allan-variance family (NIST SP 1065) with confidence intervals and noise type");
  AddSeriesOptions(cmd, o->series, false);
  AddStreamOptions(cmd, o->stream);
  cmd->add_option("--taus", o->taus,
                  "octave (default), decade, all, N-per-decade or a list of "
                  "τ in seconds");
  cmd->add_option("--stats", o->stats,
                  "adev, oadev (default), mdev, tdev, hdev, ohdev, totdev, "
                  "mtotdev, ttotdev, htotdev, theo1; comma-separated")
      ->delimiter(',');
  cmd->add_option("--confidence", o->confidence, "confidence of the χ² intervals (0.683)");
  cmd->add_option("--mtot-edf", o->mtot_edf,
                  "EDF of the mtotdev/ttotdev intervals: sp1065 (default, NIST SP 1065's "
                  "line) or stable32 (what Stable32 1.60 prints)")
      ->check(CLI::IsMember({"sp1065", "stable32"}));
  auto* fit = cmd->add_flag("--fit", o->fit,
                            "fit the noise terms (IEEE Std 952): by default quantization, "
                            "angle/velocity random walk, bias instability, rate/acceleration "
                            "random walk and ramp");
  cmd->add_option("--fit-terms", o->fit_terms,
                  "terms of --fit, comma-separated: q, n, b, k, r (default), gm "
                  "(first-order Gauss-Markov), sin (sinusoid)")
      ->delimiter(',')
      ->needs(fit);
  cmd->add_option("--fit-markov-time", o->fit_markov_time_s,
                  "fix the Gauss-Markov correlation time, s (default: searched)")
      ->needs(fit);
  cmd->add_option("--fit-sinusoid-frequency", o->fit_sinusoid_hz,
                  "fix the sinusoid frequency, Hz (default: searched)")
      ->needs(fit);
  cmd->add_option("--fit-selection", o->fit_selection,
                  "lr (default: drop terms whose removal costs Δχ² < 4), significance (drop "
                  "terms below 2σ), bic, or none (keep all)")
      ->check(CLI::IsMember({"lr", "significance", "bic", "none"}))
      ->needs(fit);
  cmd->add_option("--out", o->out, "directory for result.json");
  cmd->add_flag("--json", o->json, "print one JSON document on stdout");
  return [o]() { return RunAllan(*o); };
}

}  // namespace gyrolab::cli
