// Six-position orientations against the handbook's table (p. 15) and the direction codes.
#include "gyrolab/records/six_position.h"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>  // cross()

#include "gyrolab/core/error.h"

namespace gyrolab::records {
namespace {

const Eigen::Vector3d kN(1, 0, 0), kE(0, 1, 0), kS(-1, 0, 0), kW(0, -1, 0), kUp(0, 0, -1),
    kDown(0, 0, 1);

TEST(SixPositionOrientation, MatchesTheHandbookTableOfOaIaAndSa) {
  // Handbook p. 15: (OA, IA, SA) of positions 1-6. Exact: the vectors are 0/±1.
  const Eigen::Vector3d table[6][3] = {{kN, kW, kDown}, {kN, kE, kUp}, {kN, kUp, kW},
                                       {kN, kDown, kE}, {kUp, kN, kE}, {kUp, kS, kW}};
  for (int p = 1; p <= 6; ++p) {
    const GyroOrientation o = SixPositionOrientation(p);
    EXPECT_EQ(o.oa_n, table[p - 1][0]) << "position " << p;
    EXPECT_EQ(o.ia_n, table[p - 1][1]) << "position " << p;
    EXPECT_EQ(o.sa_n(), table[p - 1][2]) << "position " << p;
  }
}

TEST(SixPositionOrientation, EveryPositionIsARightHandedTriadWithSaEqualIaCrossOa) {
  for (int p = 1; p <= 6; ++p) {
    const GyroOrientation o = SixPositionOrientation(p);
    // Exact: products of 0/±1.
    EXPECT_EQ(o.ia_n.dot(o.oa_n), 0.0);
    EXPECT_EQ(o.ia_n.cross(o.oa_n).dot(o.sa_n()), 1.0);
  }
}

TEST(SixPositionOrientation, RejectsPositionsOutsideOneToSix) {
  EXPECT_THROW(SixPositionOrientation(0), ParameterError);
  EXPECT_THROW(SixPositionOrientation(7), ParameterError);
  EXPECT_THROW(SixPositionLabel(-1), ParameterError);
}

TEST(SixPositionLabel, NamesOaIaAndSaAsTheLabSheetDoes) {
  EXPECT_EQ(SixPositionLabel(1), "(1) OA N, IA W, SA Down");
  EXPECT_EQ(SixPositionLabel(2), "(2) OA N, IA E, SA Up");
  EXPECT_EQ(SixPositionLabel(3), "(3) OA N, IA Up, SA W");
  EXPECT_EQ(SixPositionLabel(4), "(4) OA N, IA Down, SA E");
  EXPECT_EQ(SixPositionLabel(5), "(5) OA Up, IA N, SA E");
  EXPECT_EQ(SixPositionLabel(6), "(6) OA Up, IA S, SA W");
}

TEST(ParseDirection, AcceptsShortLongAndOneLetterCodesInAnyCase) {
  EXPECT_EQ(*ParseDirection("N"), kN);
  EXPECT_EQ(*ParseDirection("north"), kN);
  EXPECT_EQ(*ParseDirection("EAST"), kE);
  EXPECT_EQ(*ParseDirection("s"), kS);
  EXPECT_EQ(*ParseDirection("West"), kW);
  EXPECT_EQ(*ParseDirection("up"), kUp);
  EXPECT_EQ(*ParseDirection("U"), kUp);
  EXPECT_EQ(*ParseDirection("DOWN"), kDown);
  EXPECT_EQ(*ParseDirection("d"), kDown);
  EXPECT_FALSE(ParseDirection("Nort").has_value());
  EXPECT_FALSE(ParseDirection(" N").has_value());
  EXPECT_FALSE(ParseDirection("").has_value());
}

TEST(DirectionCode, NamesAxisVectorsAndRejectsOthers) {
  EXPECT_EQ(*DirectionCode(kUp), "Up");
  EXPECT_EQ(*DirectionCode(kW), "W");
  // Rounding of 1e-16 (from rotations) still counts as the axis; 1e-3 does not.
  EXPECT_EQ(*DirectionCode(Eigen::Vector3d(1e-16, 1.0, -1e-16)), "E");
  EXPECT_FALSE(DirectionCode(Eigen::Vector3d(1e-3, 1.0, 0.0)).has_value());
}

TEST(OrientationLabel, WritesAxesOffTheNedAxesAsVectors) {
  GyroOrientation o;
  o.ia_n = Eigen::Vector3d(std::sqrt(0.5), 0.0, -std::sqrt(0.5));
  o.oa_n = kE;
  EXPECT_EQ(OrientationLabel(o), "OA E, IA (0.7071, 0, -0.7071), SA (0.7071, 0, 0.7071)");
}

}  // namespace
}  // namespace gyrolab::records
