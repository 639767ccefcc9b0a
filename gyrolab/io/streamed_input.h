#pragma once
// The out-of-core path to the Allan family: a series file of any size turned into its
// integrated series x (angle, velocity or phase; analysis_input.h) in bounded memory.
//
//   1. The file is read in chunks of `chunk_bytes` (SeriesChunkReader: the text parser on a
//      window of whole lines with the file's line numbers, raw samples, HDF5 hyperslabs).
//   2. Each chunk is converted to SI and integrated (PhaseIntegrator: the in-memory path's
//      compensated sum, bit for bit) and appended to a scratch file; a time column goes to a
//      second scratch file.
//   3. The time column is checked (CheckTiming on its mapping: sample indices of the whole
//      file, steps across chunk boundaries included), the gap policy applied, and it sets the
//      sample rate when none is given. A rate-type record whose τ0 comes from its time column
//      is integrated in a second pass over the scratch file, in place, chunk by chunk (τ0
//      multiplies every sample before the sum, so the sum waits for it).
//   4. x is mapped read-only: a std::span for PhaseSeries (deviations.h), whose prefix sums go
//      to the same scratch directory (`storage`).
// Scratch files are unlinked from their creation (core/memory.h): nothing is left in the
// directory after success, an error or a kill. Resident anonymous memory is a few chunks
// (~9 × chunk_bytes at worst, a text file of 2-byte lines with a time column; 2-3 × for raw
// files: the file's bytes and their doubles); the mapped
// files are page cache, written back and evicted by the kernel under memory pressure.
// Disk space: 8 bytes per sample for x, 8 more with a time column, and PhaseSeries' prefix
// sums 12 bytes per sample when MDEV, TDEV, MTOTDEV or TTOTDEV are asked for.
//
// The results are LoadAnalysisInput's, bit for bit, with the same messages in the same order
// (test/streamed_input_test.cc). Only x is produced (the Allan family needs nothing else);
// `gyrolab drift` and `gyrolab psd` stay in memory.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gyrolab/core/memory.h"
#include "gyrolab/io/analysis_input.h"
#include "gyrolab/io/series_file.h"

namespace gyrolab::io {

struct StreamOptions {
  std::string scratch_dir;                       // "" = DefaultScratchDirectory() ($TMPDIR, /tmp)
  std::size_t chunk_bytes = kDefaultChunkBytes;  // file bytes per chunk (tests use tiny ones)
};

// x of a streamed file, in a read-only mapping of an unlinked scratch file.
struct StreamedInput {
  DataKind kind = DataKind::kRate;
  double tau0_s = 0.0;
  units::NamedUnit output_unit;        // unit of y in reports
  units::NamedUnit integrated_unit;    // unit of x in reports
  std::string column;                  // the column or dataset read
  std::size_t samples = 0;             // samples in the file
  std::optional<TimingReport> timing;  // when the file has a time column
  std::vector<std::string> notes;      // timing problems accepted under GapPolicy::kIgnore
  ArrayStorage storage;                // the scratch directory, for PhaseSeries' prefix sums
  MappedRegion phase_map;              // x, SI, as doubles
  MappedRegion time_map;               // the time column, s, as doubles (empty without one)

  // x (one more point than samples for every kind but angle and phase).
  std::span<const double> phase() const { return phase_map.as<double>(); }
  std::span<const double> time_s() const { return time_map.as<double>(); }
  bool is_gyro() const { return IsGyro(kind); }
};

// Reads `path` as LoadAnalysisInput would and returns x; throws its InputErrors, and an
// InputError naming the scratch directory when that cannot hold the files.
StreamedInput StreamAnalysisInput(const std::string& path, const SeriesReadOptions& read,
                                  const AnalysisOptions& analysis,
                                  const StreamOptions& options = {});

}  // namespace gyrolab::io
