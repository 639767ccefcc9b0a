// Fuzz target: raw little-endian sample series, --format f64, f32 and i32
// (gyrolab/io/series_file.h). The first byte chooses the format and the scale; the rest is the
// file. The in-memory reader (ReadSeries) and the chunked reader (24-byte chunks) must agree;
// accepted samples are finite, and so is the analysis input the drift commands prepare from
// them (rate in deg/h at 100 Hz), or it is an InputError naming the sample.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "gyrolab/io/analysis_input.h"
#include "gyrolab/io/series_file.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using gyrolab::fuzz::AcceptsOrRejects;
using gyrolab::fuzz::FuzzFinding;
using gyrolab::fuzz::RequireFinite;
namespace io = gyrolab::io;

constexpr io::SeriesFormat kFormats[] = {io::SeriesFormat::kFloat64, io::SeriesFormat::kFloat32,
                                         io::SeriesFormat::kInt32};
// --scale values: none, an i32 pulse weight, one that overflows large samples.
constexpr double kScales[] = {1.0, 1e-6, 1e300};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static gyrolab::fuzz::ScratchInputFile file(".bin");
  if (size == 0) return 0;
  io::SeriesReadOptions options;
  options.format = kFormats[data[0] % 3];
  options.scale = kScales[(data[0] / 3) % 3];
  const std::string& path = file.Write(data + 1, size - 1);

  io::Series series;
  const bool accepted = AcceptsOrRejects([&] { series = io::ReadSeries(path, options); });
  std::vector<double> chunked;
  const bool chunked_accepted = AcceptsOrRejects([&] {
    io::SeriesChunkReader reader(path, options, 24);
    while (reader.Next()) {
      chunked.insert(chunked.end(), reader.values().begin(), reader.values().end());
    }
  });
  if (accepted != chunked_accepted ||
      (accepted && (chunked.size() != series.values.size() ||
                    (!chunked.empty() && std::memcmp(chunked.data(), series.values.data(),
                                                     chunked.size() * sizeof(double)) != 0)))) {
    FuzzFinding("in-memory and chunked raw readers differ");
  }
  if (!accepted) return 0;
  RequireFinite(series.values, "raw sample");
  AcceptsOrRejects([&] {
    const io::AnalysisInput in =
        io::PrepareAnalysisInput(series, io::DataKind::kRate, "deg/h", 100.0);
    RequireFinite(in.rate, "analysis rate");
    RequireFinite(in.phase, "analysis phase");
  });
  return 0;
}
