#include <gtest/gtest.h>

#include <string>

#include "body/legs.hpp"

namespace quadevo {
namespace {

TEST(Body, LegsAreMirroredByXor) {
  EXPECT_FALSE(is_right(kFrontLeft));
  EXPECT_TRUE(is_right(kFrontRight));
  EXPECT_TRUE(is_hind(kHindLeft));
  EXPECT_EQ(kFrontLeft ^ 3, kHindRight);  // the diagonal
}

TEST(Body, NamesAreTheTracesAndRobotFilesNames) {
  EXPECT_EQ(std::string(leg_name(kFrontLeft)), "leg1");
  EXPECT_EQ(std::string(leg_name(kHindRight)), "leg4");
  EXPECT_EQ(std::string(leg_name(kLegs)), "leg?");
  EXPECT_EQ(std::string(phys_joint_name(kHipY)), "hip_y");
  EXPECT_EQ(std::string(phys_joint_name(kHipX)), "hip_x");
  EXPECT_EQ(std::string(phys_joint_name(kKnee)), "knee");
  EXPECT_EQ(std::string(phys_joint_name(kAnkle)), "ankle");
  EXPECT_EQ(std::string(phys_joint_name(-1)), "joint?");
}

}  // namespace
}  // namespace quadevo
