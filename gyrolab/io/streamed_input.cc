#include "gyrolab/io/streamed_input.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "gyrolab/core/error.h"

namespace gyrolab::io {

StreamedInput StreamAnalysisInput(const std::string& path, const SeriesReadOptions& read,
                                  const AnalysisOptions& analysis, const StreamOptions& options) {
  // What can be checked before reading: units, a given sample rate.
  const AnalysisUnits units =
      ResolveAnalysisUnits(analysis.kind, analysis.unit, analysis.output_unit);
  if (analysis.sample_rate_hz != 0.0) ResolveSampleRate(analysis.sample_rate_hz, nullptr, path);
  StreamedInput in;
  in.kind = analysis.kind;
  in.output_unit = units.output;
  in.integrated_unit = units.integrated;
  in.storage.scratch_dir =
      options.scratch_dir.empty() ? DefaultScratchDirectory() : options.scratch_dir;

  // Pass 1: chunks → SI → x, appended to the scratch file. A rate-type kind whose τ0 comes
  // from the time column stores its samples instead (at x's positions, after x_0).
  SeriesChunkReader reader(path, read, options.chunk_bytes);
  ScratchFile phase(in.storage.scratch_dir);
  std::optional<ScratchFile> times;
  const double given_tau0 = analysis.sample_rate_hz != 0.0 ? 1.0 / analysis.sample_rate_hz : 0.0;
  PhaseIntegrator integrator(analysis.kind, units.input.si, given_tau0, path);
  const bool deferred = integrator.needs_tau0() && given_tau0 == 0.0;
  if (integrator.leading_zero()) {
    const double zero = 0.0;
    phase.Append(&zero, sizeof zero);
  }
  while (reader.Next()) {
    const std::span<double> chunk = reader.values();
    if (!deferred) integrator.Convert(chunk);
    phase.Append(chunk.data(), chunk.size_bytes());
    if (!reader.time_s().empty()) {
      if (!times) times.emplace(in.storage.scratch_dir);
      times->Append(reader.time_s().data(), reader.time_s().size_bytes());
    }
    in.samples += chunk.size();
  }
  in.column = reader.column();

  // The time column: checked on its mapping, then the sample rate.
  if (times) {
    in.time_map = times->Map();
    in.timing = CheckTiming(in.time_s());
    if (auto note = ApplyGapPolicy(*in.timing, in.time_s(), analysis.gaps, path); !note.empty()) {
      in.notes.push_back(std::move(note));
    }
  }
  const double rate_hz =
      ResolveSampleRate(analysis.sample_rate_hz, in.timing ? &*in.timing : nullptr, path);
  if (in.samples < 2) {
    throw InputError(path + ": " + std::to_string(in.samples) +
                     " sample(s); an analysis needs at least 2");
  }
  in.tau0_s = 1.0 / rate_hz;

  // Pass 2 (τ0 from the time column): integrate the stored samples in place, chunk by chunk.
  if (deferred) {
    PhaseIntegrator late(analysis.kind, units.input.si, in.tau0_s, path);
    const std::size_t per_chunk = std::max<std::size_t>(options.chunk_bytes / sizeof(double), 1);
    std::vector<double> work(per_chunk);
    for (std::size_t k = 1; k <= in.samples; k += per_chunk) {
      const std::size_t count = std::min(per_chunk, in.samples + 1 - k);
      const std::span<double> piece(work.data(), count);
      phase.Read(k * sizeof(double), piece.data(), piece.size_bytes());
      late.Convert(piece);
      phase.Write(k * sizeof(double), piece.data(), piece.size_bytes());
    }
  }
  in.phase_map = phase.Map();
  return in;
}

}  // namespace gyrolab::io
