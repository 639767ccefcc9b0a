// gyrolab psd --input FILE --data KIND --units U [--rate-hz F] [--segment N] [--overlap X]
//             [--window hann|rectangular] [--stream] [--chunk-size SIZE] [--memory-limit SIZE]
//             [--json] [--out DIR]
#include <unistd.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.h"
#include "gyrolab/core/error.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/jobs/series/rate_stream.h"
#include "gyrolab/reduction/series/drift/psd.h"
#include "output.h"
#include "series_options.h"

namespace gyrolab::cli {

Action AddPsdCommand(CLI::App& app) {
  struct PsdCli {
    SeriesCli series;
    std::size_t segment = 4096;
    double overlap = 0.5;
    std::string window = "hann";
    StreamCli stream;
    std::string out;
    bool json = false;
  };
  auto o = std::make_shared<PsdCli>();
  auto* cmd = app.add_subcommand("psd", "One-sided power spectral density by Welch's method");
  AddSeriesOptions(cmd, o->series, false);
  cmd->add_option("--segment", o->segment, "segment length, samples (default 4096)");
  cmd->add_option("--overlap", o->overlap, "segment overlap fraction (default 0.5)");
  cmd->add_option("--window", o->window, "hann (default) or rectangular")
      ->check(CLI::IsMember({"hann", "rectangular"}));
  AddStreamOptions(cmd, o->stream);
  cmd->add_option("--out", o->out, "directory for result.json and psd.csv");
  cmd->add_flag("--json", o->json, "print one JSON document on stdout");
  return [o]() {
    const std::string& path = o->series.inputs.front();
    reduction::drift::WelchOptions options;
    options.segment_length = o->segment;
    options.overlap = o->overlap;
    options.window = o->window == "hann" ? reduction::drift::Window::kHann
                                         : reduction::drift::Window::kRectangular;
    try {
      options.Validate();
    } catch (const ParameterError& e) {
      throw InputError(std::string("--segment/--overlap: ") + e.what());
    }
    // In memory, or in one pass over the file in bounded memory (the same spectrum).
    reduction::drift::Spectrum spectrum;
    units::NamedUnit output_unit;
    std::vector<std::string> notes;
    const bool progress = isatty(STDERR_FILENO) != 0;  // nothing when piped
    if (progress) std::cerr << "gyrolab psd: " << path << " …\r" << std::flush;
    if (ShouldStream(o->stream, o->series, path, kPsdInMemoryBytesPerSample)) {
      const jobs::RateStream in(path, ReadOptionsOf(o->series), AnalysisOptionsOf(o->series),
                                StreamOptionsOf(o->stream));
      reduction::drift::WelchStream welch(in.size(), 1.0 / in.tau0_s(), options);
      in.ForEach([&](std::span<double> rate) { welch.Add(rate); });
      spectrum = welch.Finish();
      output_unit = in.output_unit();
      notes = in.notes();
    } else {
      const io::AnalysisInput in = LoadAnalysisInput(o->series, path);
      spectrum = reduction::drift::WelchPsd(in.rate, 1.0 / in.tau0_s, options);
      output_unit = in.output_unit;
      notes = in.notes;
    }
    if (progress) std::cerr << std::string(60, ' ') << '\r' << std::flush;
    const double u2 = output_unit.si * output_unit.si;
    const std::string unit = fmt::format("({})^2/Hz", output_unit.name);
    std::vector<double> density(spectrum.density.size());
    for (std::size_t k = 0; k < density.size(); ++k) density[k] = spectrum.density[k] / u2;
    // The white level: median density above the lowest tenth of the band (robust to 1/f and
    // peaks). One-sided S₁ = 2N² for white noise of coefficient N, so N = √(S₁/2).
    std::vector<double> upper(density.begin() + static_cast<long>(density.size() / 10),
                              density.end());
    std::nth_element(upper.begin(), upper.begin() + static_cast<long>(upper.size() / 2),
                     upper.end());
    const double median = upper[upper.size() / 2];
    Figures figures = {
        {"median_density", median, unit, std::nan(""), {}, "median over the upper 90 % of band"},
        {"white_noise_coefficient",
         std::sqrt(median / 2.0),
         fmt::format("{}/sqrt(Hz)", output_unit.name),
         std::nan(""),
         {},
         "√(S₁/2): the two-sided white level, N for white rate (IEEE Std 952)"},
        {"resolution", spectrum.resolution_hz, "Hz", std::nan(""), {}, "frequency step"},
        {"segments", static_cast<double>(spectrum.segments), "1", std::nan(""), {}, ""}};
    nlohmann::json doc = io::ResultDocument("psd", figures);
    doc["psd"] = {{"frequency_hz", spectrum.frequency_hz},
                  {"density", density},
                  {"unit", unit},
                  {"convention", spectrum.convention}};
    doc["notes"] = notes;
    std::ostringstream csv;
    if (!o->out.empty()) {
      csv << "# " << spectrum.convention << "\nfrequency_hz,density_" << unit << "\n";
      for (std::size_t k = 0; k < density.size(); ++k) {
        csv << fmt::format("{},{}\n", spectrum.frequency_hz[k], density[k]);
      }
    }
    return Emit(
        o->out, o->json, doc,
        io::FiguresTable(figures) + "convention: " + spectrum.convention + "\n" + NoteLines(notes),
        "psd.csv", csv.str());
  };
}

}  // namespace gyrolab::cli
