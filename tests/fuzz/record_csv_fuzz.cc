// Fuzz target: the record CSV (gyrolab/records/csv.h). A record the parser accepts must
// validate, hold only finite samples, and — when WriteRecordCsv can write it — read back with
// the same times, channels and segments bit for bit (the format's round-trip promise).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>

#include "gyrolab/records/csv.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using gyrolab::fuzz::AcceptsOrRejects;
using gyrolab::fuzz::FuzzFinding;
using gyrolab::fuzz::RequireFinite;
using gyrolab::records::TestRecord;

// Bitwise equality of two sample vectors (NaN-safe, −0 ≠ +0).
bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

bool SameChannels(const std::vector<gyrolab::records::Channel>& a,
                  const std::vector<gyrolab::records::Channel>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].quantity != b[i].quantity || !SameBits(a[i].values, b[i].values)) return false;
  }
  return true;
}

void CheckAccepted(const TestRecord& record) {
  try {
    record.Validate();
  } catch (const gyrolab::InputError& e) {
    FuzzFinding(std::string("a parsed record does not validate: ") + e.what());
  }
  RequireFinite(record.time_s, "time_s");
  for (const auto& c : record.readouts) RequireFinite(c.values, "readout " + c.quantity);
  for (const auto& c : record.truth) RequireFinite(c.values, "truth " + c.quantity);

  // Round trip: what the writer writes, the reader reads back unchanged.
  std::ostringstream out;
  if (!AcceptsOrRejects([&] { gyrolab::records::WriteRecordCsv(record, out); })) return;
  TestRecord back;
  try {
    back = gyrolab::records::ParseRecordCsv(out.str(), "written.csv", true);
  } catch (const gyrolab::Error& e) {
    FuzzFinding(std::string("a written record does not read back: ") + e.what() + "\n" + out.str());
  }
  if (!SameBits(record.time_s, back.time_s) || !SameChannels(record.readouts, back.readouts) ||
      !SameChannels(record.truth, back.truth) || record.segments.size() != back.segments.size()) {
    FuzzFinding("a written record reads back different:\n" + out.str());
  }
  for (std::size_t i = 0; i < record.segments.size(); ++i) {
    const auto &s = record.segments[i], &t = back.segments[i];
    if (s.position != t.position || s.begin != t.begin || s.end != t.end ||
        s.orientation.ia_n != t.orientation.ia_n || s.orientation.oa_n != t.orientation.oa_n) {
      FuzzFinding("segment " + std::to_string(i) + " reads back different:\n" + out.str());
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = gyrolab::fuzz::AsText(data, size);
  // Both ways a caller reads a record: with its own latitude_deg line, and with the latitude
  // given by the caller (`--latitude`).
  for (const bool latitude_from_caller : {false, true}) {
    TestRecord record;
    if (AcceptsOrRejects([&] {
          record = gyrolab::records::ParseRecordCsv(text, "fuzz.csv", latitude_from_caller);
        })) {
      CheckAccepted(record);
    }
  }
  return 0;
}
