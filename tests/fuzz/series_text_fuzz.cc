// Fuzz target: text sample series (gyrolab/io/series_file.h). Each input is read three ways:
// ParseTextSeries from memory with the default column choice and with --column 2 --time-column
// 1, and the chunked reader (SeriesChunkReader, 64-byte chunks) from a file, which must give the
// same samples and the same message word for word. Accepted samples are finite; an analysis
// input prepared from them (rate in deg/h at 100 Hz) is finite or an InputError.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "gyrolab/io/analysis_input.h"
#include "gyrolab/io/series_file.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using gyrolab::fuzz::FuzzFinding;
using gyrolab::fuzz::RequireFinite;
namespace io = gyrolab::io;

// What a reader returned: the samples, or the message it rejected the input with.
struct Outcome {
  std::vector<double> values, time_s;
  std::string error;
};

template <class F>
Outcome Capture(F&& read) {
  Outcome o;
  try {
    read(o);
  } catch (const gyrolab::InputError& e) {
    o.error = e.what();
  } catch (const gyrolab::ConfigError& e) {
    o.error = e.what();
  } catch (const gyrolab::ParameterError& e) {
    o.error = e.what();
  }
  return o;
}

bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static gyrolab::fuzz::ScratchInputFile file(".txt");
  const std::string text(gyrolab::fuzz::AsText(data, size));
  const std::string& path = file.Write(data, size);
  io::SeriesReadOptions chosen;
  chosen.column = "2";
  chosen.time_column = "1";
  for (const io::SeriesReadOptions& options : {io::SeriesReadOptions{}, chosen}) {
    const Outcome whole = Capture([&](Outcome& o) {
      io::Series s = io::ParseTextSeries(text, path, options);
      o.values = std::move(s.values);
      o.time_s = std::move(s.time_s);
    });
    const Outcome chunked = Capture([&](Outcome& o) {
      io::SeriesChunkReader reader(path, options, 64);
      while (reader.Next()) {
        o.values.insert(o.values.end(), reader.values().begin(), reader.values().end());
        o.time_s.insert(o.time_s.end(), reader.time_s().begin(), reader.time_s().end());
      }
    });
    // The chunked reader stops at its first error; samples before it may have been returned.
    if (whole.error != chunked.error ||
        (whole.error.empty() &&
         (!SameBits(whole.values, chunked.values) || !SameBits(whole.time_s, chunked.time_s)))) {
      FuzzFinding("in-memory and chunked text readers differ: '" + whole.error + "' vs '" +
                  chunked.error + "'");
    }
    if (!whole.error.empty()) continue;
    RequireFinite(whole.values, "text sample");
    RequireFinite(whole.time_s, "text time");
    // The analysis input the drift commands build from it.
    io::Series series;
    series.values = whole.values;
    series.source = path;
    gyrolab::fuzz::AcceptsOrRejects([&] {
      const io::AnalysisInput in =
          io::PrepareAnalysisInput(series, io::DataKind::kRate, "deg/h", 100.0);
      RequireFinite(in.rate, "analysis rate");
      RequireFinite(in.phase, "analysis phase");
    });
  }
  return 0;
}
