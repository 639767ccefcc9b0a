#include "gyrolab/records/servo_positions.h"

#include <array>
#include <string>

#include "gyrolab/core/contracts.h"

namespace gyrolab::records {
namespace {

struct ServoPosition {
  Eigen::Vector3d ia, oa;
  const char* label;
};

const std::array<ServoPosition, kServoPositionCount>& Positions() {
  const Eigen::Vector3d N(1, 0, 0), E(0, 1, 0), S(-1, 0, 0), W(0, -1, 0), D(0, 0, 1), U(0, 0, -1);
  static const std::array<ServoPosition, kServoPositionCount> positions = {{
      {U, N, "(1) IA Up, OA N, SA W"},
      {D, N, "(2) IA Down, OA N, SA E"},
      {N, W, "(3) IA N, OA W, SA Up"},
      {N, E, "(4) IA N, OA E, SA Down"},
      {S, E, "(5) IA S, OA E, SA Up"},
      {S, W, "(6) IA S, OA W, SA Down"},
  }};
  return positions;
}

const ServoPosition& At(int position) {
  Require(position >= 1 && position <= kServoPositionCount, "servo test position",
          std::to_string(position) + " is outside 1-6");
  return Positions()[static_cast<std::size_t>(position - 1)];
}

}  // namespace

GyroOrientation ServoPositionOrientation(int position) {
  const ServoPosition& p = At(position);
  return {p.ia, p.oa};
}

std::string ServoPositionLabel(int position) { return At(position).label; }

int ServoSegmentCode(int series, int position) {
  At(position);
  Require(series >= 1 && series <= 9, "servo test series",
          std::to_string(series) + " is outside 1-9");
  return 10 * series + position;
}

}  // namespace gyrolab::records
