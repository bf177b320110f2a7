// tests/world/gripper_test.cpp: arm, fingers, optical barrier, conductivity, grasp, lifting.
#include <gtest/gtest.h>

#include "support.h"

using namespace categorize;
using namespace categorize::world;
using namespace categorize::world::test;

namespace {
constexpr double kGripAhead = 0.038;  // m, gripper centre ahead of the robot centre when lowered

struct Trial {
  bool between = false, held = false, lifted = false;
  double barrier = 0, conductivity = 0, weight = 0, lift_height = 0, gripper = 0;
};

// lower the arm over an object placed at the gripper, close, lift, then open
Trial grasp_and_lift(const ObjectKind& k, double error_prob = 0, std::uint64_t seed = 1) {
  WorldParams p = quiet_params(0.5, 0.5, 0);
  p.conductivity_error_prob = error_prob;
  World w(p, {k}, seed);
  w.place_object(0, 0.5 + kGripAhead, 0.5);
  Trial t;
  run(w, drive(0, 0, 255, 0), 30);  // lower, open
  EXPECT_GT(w.observation().arm, 250);
  t.between = w.object_between_fingers() == 0;
  t.barrier = w.observation().barrier;
  EXPECT_EQ(w.observation().conductivity, 0);  // not touching yet
  run(w, drive(0, 0, 255, 255), 15);  // close
  t.held = w.held_object() == 0;
  t.conductivity = w.observation().conductivity;
  t.gripper = w.observation().gripper;
  run(w, drive(0, 0, 128, 255), 30);  // lift (straight up)
  EXPECT_LT(w.robot_tilt(), 0.1);  // not tipped over by the load
  t.lifted = w.held_object_lifted();
  t.weight = w.observation().weight;
  t.lift_height = w.objects()[0].z - k.height / 2;
  run(w, drive(0, 0, 128, 0), 10);  // open
  EXPECT_EQ(w.held_object(), -1);
  return t;
}
}  // namespace

TEST(Arm, ReadingsFollowTheCommandsAndRawScales) {
  WorldParams p = quiet_params(0.5, 0.5, 0);
  World w(p, {}, 1);
  for (double target : {255.0, 200.0, 128.0, 60.0, 0.0}) {
    run(w, drive(0, 0, target, 0), 40);
    EXPECT_NEAR(w.observation().arm, target, 3) << target;
  }
  for (double target : {0.0, 128.0, 255.0}) {
    run(w, drive(0, 0, 128, target), 20);
    EXPECT_NEAR(w.observation().gripper, target, 3) << target;
  }
  // the robot stays upright and in place with the arm anywhere
  EXPECT_LT(std::fabs(w.robot_pose().x - 0.5), 0.003);
  EXPECT_LT(w.robot_tilt(), 0.06);
}

TEST(Gripper, LiftsALightPegAndReportsItsKind) {
  const Trial t = grasp_and_lift(kind("conductive", 1, 0.015, 0.003, "striped", 0.9, true));
  EXPECT_TRUE(t.between);
  EXPECT_EQ(t.barrier, 255);
  EXPECT_TRUE(t.held);
  EXPECT_EQ(t.conductivity, 255);
  EXPECT_NEAR(t.gripper, 255 * (0.021 - 0.0075) / 0.020, 10);  // fingers stop on the 15 mm peg
  EXPECT_TRUE(t.lifted);
  EXPECT_GT(t.lift_height, 0.02);
  EXPECT_GT(t.weight, 50);  // 3 g = 0.029 N of 0.05 N full scale
  EXPECT_LT(t.weight, 250);
}

TEST(Gripper, PlainPegReadsNotConductive) {
  const Trial t = grasp_and_lift(kind("plain", 1));
  EXPECT_TRUE(t.held);
  EXPECT_EQ(t.barrier, 255);
  EXPECT_EQ(t.conductivity, 0);
  EXPECT_TRUE(t.lifted);
}

TEST(Gripper, TooHeavyPegStaysOnTheFloorAndWeightSaysSo) {
  const Trial t = grasp_and_lift(kind("large", 1, 0.03, 0.06));
  EXPECT_TRUE(t.between);
  EXPECT_TRUE(t.held);
  EXPECT_NEAR(t.gripper, 255 * (0.021 - 0.015) / 0.020, 10);
  EXPECT_FALSE(t.lifted);
  EXPECT_LT(t.lift_height, 0.002);
  EXPECT_EQ(t.weight, 0);
}

TEST(Gripper, LiftingIsDecidedByMassAgainstArmTorque) {
  // same 1.5 cm peg, growing mass: light ones lift, heavy ones do not (no flag involved)
  EXPECT_TRUE(grasp_and_lift(kind("m", 1, 0.015, 0.008)).lifted);
  EXPECT_FALSE(grasp_and_lift(kind("m", 1, 0.015, 0.030)).lifted);
}

TEST(Gripper, EmptyGripperSensesNothing) {
  WorldParams p = quiet_params(0.5, 0.5, 0);
  World w(p, {kind("peg", 1)}, 2);
  w.place_object(0, 0.8, 0.8);
  run(w, drive(0, 0, 255, 255), 40);
  EXPECT_EQ(w.observation().barrier, 0);
  EXPECT_EQ(w.observation().conductivity, 0);
  EXPECT_EQ(w.observation().weight, 0);
  EXPECT_EQ(w.held_object(), -1);
  EXPECT_GT(w.observation().gripper, 250);
}

TEST(Gripper, ConductivityErrorsFollowTheirProbability) {
  int wrong = 0;
  const int n = 20;
  for (int s = 0; s < n; ++s) {
    WorldParams p = quiet_params(0.5, 0.5, 0);
    p.conductivity_error_prob = 0.5;
    World w(p, {kind("plain", 1)}, 100 + s);
    w.place_object(0, 0.5 + kGripAhead, 0.5);
    run(w, drive(0, 0, 255, 0), 25);
    run(w, drive(0, 0, 255, 255), 10);
    wrong += w.observation().conductivity > 0;
  }
  EXPECT_GT(wrong, 3);
  EXPECT_LT(wrong, 17);
}

TEST(Gripper, CollectedObjectRespawnsOrIsRemoved) {
  for (bool respawn : {true, false}) {
    WorldParams p = quiet_params(0.5, 0.5, 0);
    p.respawn_collected = respawn;
    World w(p, {kind("peg", 3)}, 3);
    w.place_object(0, 0.5 + kGripAhead, 0.5);
    run(w, drive(0, 0, 255, 0), 30);
    run(w, drive(0, 0, 255, 255), 15);
    ASSERT_EQ(w.held_object(), 0);
    w.take_held_object();
    EXPECT_EQ(w.held_object(), -1);
    EXPECT_EQ(w.objects()[0].present, respawn);
    if (respawn) {
      const auto& o = w.objects()[0];
      EXPECT_GT(std::hypot(o.x - 0.5, o.y - 0.5), 0.1);
    }
    run(w, drive(0, 0, 255, 255), 20);
    EXPECT_EQ(w.held_object(), -1);
    EXPECT_EQ(w.observation().barrier, 0);
  }
}

// the haptic loop of [H] / the grasp of [S]: drive up to a peg until it touches the body, stop,
// lower the arm, close: the peg touching the front is between the fingers and gets gripped
TEST(Gripper, PegPushedAgainstTheBodyFrontCanBeGripped) {
  for (double diameter : {0.015, 0.03}) {
    WorldParams p = quiet_params(0.5, 0.5, 0);
    World w(p, {kind("peg", 1, diameter, diameter < 0.02 ? 0.003 : 0.06)}, 7);
    w.place_object(0, 0.6, 0.503);
    int s = 0;
    while (s++ < 100 && std::max(w.observation().ir[2], w.observation().ir[3]) < 1000) w.step(drive(0.03, 0.03, 128, 0));
    ASSERT_LT(s, 100);
    run(w, drive(0, 0, 255, 0), 25);
    EXPECT_EQ(w.object_between_fingers(), 0) << diameter;
    run(w, drive(0, 0, 255, 255), 15);
    EXPECT_EQ(w.held_object(), 0) << diameter;
    run(w, drive(0, 0, 128, 255), 30);
    EXPECT_EQ(w.held_object_lifted(), diameter < 0.02) << diameter;
  }
}

// physics.rest_arm: an arm-gripper at rest rides on the chassis, and wakes for a command or a contact
TEST(RestingArm, RestsWhenStillAndWakesForACommandWithItsReadingsUnchanged) {
  World w(quiet_params(0.5, 0.5, 0), {}, 1);
  w.step(drive(0.02, 0.02, 150, 0));
  EXPECT_FALSE(w.arm_resting());  // the build pose is not the commanded one
  run(w, drive(0.02, 0.02, 150, 0), 20);
  ASSERT_TRUE(w.arm_resting());
  const double arm = w.observation().arm, gripper = w.observation().gripper;
  run(w, drive(0.03, 0.01, 150, 0), 30);  // driving and turning carries the arm along
  EXPECT_TRUE(w.arm_resting());
  EXPECT_NEAR(w.observation().arm, arm, 1e-9);
  EXPECT_NEAR(w.observation().gripper, gripper, 1e-9);
  w.step(drive(0.03, 0.01, 150, 100));  // a gripper command wakes it
  EXPECT_FALSE(w.arm_resting());
  EXPECT_GT(w.observation().gripper, gripper + 5);
  run(w, drive(0, 0, 60, 100), 40);  // and an arm command moves it as before
  EXPECT_NEAR(w.observation().arm, 60, 3);
}

TEST(RestingArm, AContactOnTheFingersWakesIt) {
  // the lowered gripper reaches ~4 cm ahead of the centre, beyond the body (2.75 cm): driving at a
  // wall, the fingers touch it first
  WorldParams p = quiet_params(0.5, 0.5, 0);
  World w(p, {}, 1);
  run(w, drive(0, 0, 255, 0), 30);
  ASSERT_TRUE(w.arm_resting());
  int steps = 0;
  while (w.arm_resting() && steps < 400) {
    w.step(drive(0.04, 0.04, 255, 0));
    ++steps;
  }
  EXPECT_FALSE(w.arm_resting());
  const double gap = p.arena_size - w.robot_pose().x;  // centre to wall
  EXPECT_GT(gap, 0.035);  // woken by the fingers, before the body reached the wall
  EXPECT_LT(gap, 0.05);
}

// measured: 0.007 mm over 0.91 m; 0.1 mm if the resting parts' weight acted at the chassis' origin
TEST(RestingArm, ChangesTheRobotsPathByLessThanFiftyMicronsPerMetre) {
  auto final_pose = [](bool rest) {
    WorldParams p = quiet_params(0.3, 0.3, 0.4);
    p.rest_arm = rest;
    World w(p, {}, 1);
    double travelled = 0;
    Pose last = w.robot_pose();
    int resting = 0;
    for (long s = 0; s < 300; ++s) {
      w.step(scripted_command(s));
      resting += w.arm_resting();
      const Pose now = w.robot_pose();
      travelled += std::hypot(now.x - last.x, now.y - last.y);
      last = now;
    }
    if (rest) {
      EXPECT_GT(resting, 290);
    }
    return std::array<double, 4>{last.x, last.y, last.heading, travelled};
  };
  const auto on = final_pose(true), off = final_pose(false);
  EXPECT_GT(off[3], 0.5);
  EXPECT_LT(std::hypot(on[0] - off[0], on[1] - off[1]), 5e-5 * off[3]);
  EXPECT_LT(std::fabs(wrap(on[2] - off[2])), 1e-4);
}

TEST(RestingArm, FingersRestOnAMovingArmWhichMovesAsWithoutResting) {
  auto arm_readings = [](bool rest) {
    WorldParams p = quiet_params(0.5, 0.5, 0);
    p.rest_arm = rest;
    World w(p, {}, 1);
    std::vector<double> arm;
    int fingers_resting = 0;
    for (double target : {255.0, 60.0, 200.0}) {
      for (int i = 0; i < 30; ++i) {
        w.step(drive(0.01, 0.01, target, 0));
        arm.push_back(w.observation().arm);
        fingers_resting += w.fingers_resting() && !w.arm_resting();
      }
    }
    if (rest) {
      EXPECT_GT(fingers_resting, 30);  // the arm moves with the fingers resting on it
    }
    return arm;
  };
  const auto on = arm_readings(true), off = arm_readings(false);
  double worst = 0;
  for (std::size_t i = 0; i < on.size(); ++i) worst = std::max(worst, std::fabs(on[i] - off[i]));
  EXPECT_LT(worst, 1.0);  // raw units of 0..255; measured 0.33
}
