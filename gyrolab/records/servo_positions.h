#pragma once
// The six positions of the six-position SERVO test (handbook pp. 13-14, fig 13; derivation in
// docs/gyro/servo-test.md). The servo table turns the case about IA, so the table keeps turning
// only while the earth rate along IA dominates the drift ("the component of earth's rate
// along the gyro input axis is greater than the algebraic sum of mass unbalance and
// restraints", p. 13): every position has IA vertical or along the meridian.
//
//   position   IA      OA      SA      earth rate along IA   gravity (specific force g·Up)
//   (1)        Up      N       W       +ω_e sin λ            along +IA
//   (2)        Down    N       E       −ω_e sin λ            along −IA
//   (3)        N       W       Up      +ω_e cos λ            along +SA
//   (4)        N       E       Down    +ω_e cos λ            along −SA
//   (5)        S       E       Up      −ω_e cos λ            along +SA
//   (6)        S       W       Down    −ω_e cos λ            along −SA
// (SA = IA × OA in every position.) A record holds several series of the six; a segment's
// position number is 10·series + position (11-16, 21-26, ...), so a record CSV keeps each
// series' segments apart.
#include <string>

#include "gyrolab/records/test_record.h"

namespace gyrolab::records {

inline constexpr int kServoPositionCount = 6;

// Case orientation of servo position `position` (1-6). Throws ParameterError otherwise.
GyroOrientation ServoPositionOrientation(int position);
// "(3) IA N, OA W, SA Up". Throws ParameterError for a position outside 1-6.
std::string ServoPositionLabel(int position);
// Segment position number of `position` (1-6) in series `series` (1-9): 10·series + position.
int ServoSegmentCode(int series, int position);

}  // namespace gyrolab::records
