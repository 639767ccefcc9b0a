// Fuzz target: HDF5 sample series (gyrolab/io/hdf5_series.h), dataset "/x" of a file made of
// the input bytes (written to a scratch file: the reader takes a path, like the CLI). Read
// whole (ReadSeries) and in hyperslabs of 3 samples, which must agree; accepted samples are
// finite. The parser of the container is libhdf5 itself (not instrumented): what this target
// tests is gyrolab's use of it — the dataset checks, shapes, types and hyperslab reads.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "gyrolab/io/hdf5_series.h"
#include "gyrolab/io/series_file.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using gyrolab::fuzz::AcceptsOrRejects;
using gyrolab::fuzz::FuzzFinding;
namespace io = gyrolab::io;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static gyrolab::fuzz::ScratchInputFile file(".h5");
  const std::string& path = file.Write(data, size);
  io::SeriesReadOptions options;
  options.format = io::SeriesFormat::kHdf5;
  options.column = "/x";
  io::Series series;
  const bool accepted = AcceptsOrRejects([&] { series = io::ReadSeries(path, options); });
  std::vector<double> chunked;
  const bool chunked_accepted = AcceptsOrRejects([&] {
    io::SeriesChunkReader reader(path, options, 3 * sizeof(double));
    while (reader.Next()) {
      chunked.insert(chunked.end(), reader.values().begin(), reader.values().end());
    }
  });
  if (accepted != chunked_accepted ||
      (accepted && (chunked.size() != series.values.size() ||
                    (!chunked.empty() && std::memcmp(chunked.data(), series.values.data(),
                                                     chunked.size() * sizeof(double)) != 0)))) {
    FuzzFinding("whole and hyperslab HDF5 reads differ");
  }
  if (accepted) gyrolab::fuzz::RequireFinite(series.values, "HDF5 sample");
  return 0;
}
