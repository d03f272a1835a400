#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/csv/demonstration_csv.hpp"

using namespace mimic;

namespace {
std::string error_of(const std::string& csv) {
  try {
    demonstration_from_csv(csv);
  } catch (const InputError& e) {
    return e.what();
  }
  return "none";
}
}  // namespace

TEST(TrajectoryCsv, LayoutsByColumnCount) {
  const Demonstration a = demonstration_from_csv("0,1,2,3\n0.5,1,2,4\n");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a.position[1].z(), 4);
  EXPECT_EQ(a.grip[1], 0);
  const Demonstration b = demonstration_from_csv("0,1,2,3,1\n1,1,2,3,0\n");
  EXPECT_EQ(b.grip[0], 1);
  const Demonstration c = demonstration_from_csv("0,1,2,3,0,1,0,0\n1,1,2,3,1,0,0,0\n");
  EXPECT_NEAR(c.orientation[0].x(), 1, 1e-12);  // (qw, qx, qy, qz) = (0, 1, 0, 0)
  const Demonstration d = demonstration_from_csv("0,1,2,3,1,0,0,0,1\n");
  EXPECT_EQ(d.grip[0], 1);
}

TEST(TrajectoryCsv, WithoutAQuaternionTheGripperPointsDown) {
  // A flat hand's gripper: its approach (x) straight down, its fingers' closing line (y) along y.
  const Demonstration d = demonstration_from_csv("t,x,y,z\n0,0.4,0,0.2\n1,0.5,0,0.2\n");
  for (const Quat& q : d.orientation) {
    EXPECT_TRUE((q * Vec3::UnitX()).isApprox(-Vec3::UnitZ(), 1e-12));
    EXPECT_TRUE((q * Vec3::UnitY()).isApprox(Vec3::UnitY(), 1e-12));
  }
}

TEST(TrajectoryCsv, HeaderCommentsBlankLinesAndCrlf) {
  const Demonstration d = demonstration_from_csv(
      "# recorded by hand\r\ngrip, t, x, y, z\r\n\r\n1, 0.0, 0.1, 0.2, 0.3\r\n0, 0.1, 0.1, 0.2, 0.4\r\n");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d.grip[0], 1);
  EXPECT_EQ(d.position[1].z(), 0.4);
}

TEST(TrajectoryCsv, ErrorsNameTheLine) {
  EXPECT_EQ(error_of("0,1,2,3\n0.1,1,x,3\n"), "line 2, column y: 'x' is not a number");
  EXPECT_EQ(error_of("0,1,2,3\n0.1,1,2\n"), "line 2: has 3 columns, the first row has 4");
  EXPECT_EQ(error_of("0,1,2,3\n0,1,2,3\n"), "line 2: time 0 does not increase");
  EXPECT_EQ(error_of("0,1,2,3\n0.1,nan,2,3\n"), "line 2, column x: must be finite");
  EXPECT_EQ(error_of("0,1,2,3\n0.1,inf,2,3\n"), "line 2, column x: must be finite");
  EXPECT_EQ(error_of("0,1,2\n"), "line 1: has 3 columns; expected t,x,y,z[,qw,qx,qy,qz][,grip] (4, 5, 8 or 9 columns) or a header");
  EXPECT_EQ(error_of("t,x,y,q\n"), "line 1: unknown column 'q' (expected t, x, y, z, qw, qx, qy, qz, grip)");
  EXPECT_EQ(error_of("t,x,y,z,qw\n"), "line 1: give all of qw, qx, qy, qz or none");
  EXPECT_EQ(error_of("0,1,2,3,0,0,0,0\n"), "line 1: quaternion (qw, qx, qy, qz) is not of unit length");
  EXPECT_EQ(error_of("0,1,2,3,2\n"), "line 1, column grip: must be between 0 (open) and 1 (closed)");
  EXPECT_EQ(error_of("# nothing\n"), "demo: has no samples");
}
