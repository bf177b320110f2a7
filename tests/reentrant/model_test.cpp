// tests/reentrant/model_test.cpp: the [H] controller on synthetic Observations: sizes, parameter
// table, determinism, zero allocation per step, and the reflexes of the attentional loops.
#include "models/reentrant/model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "support/alloc_counter.h"

using namespace categorize;
using namespace categorize::reentrant;


namespace {
constexpr int W = robot::kCameraWidth, H = robot::kCameraHeight;

ReentrantParams quiet() {  // defaults without the random wander / unit noise
  ReentrantParams p = default_reentrant_params();
  p.wander_sd = 0;
  p.noise = 0;
  return p;
}

// the haptic loop alone: the skin lowers the arm without the focus gate (which has its own test)
ReentrantParams haptic_only() {
  ReentrantParams p = quiet();
  p.focus_memory = 0;
  return p;
}

robot::Observation empty_scene() {
  robot::Observation o;
  o.camera.fill(55);  // dark floor
  for (int y = 0; y < 50; ++y)
    for (int x = 0; x < W; ++x) o.camera[y * W + x] = 25;  // background above the horizon
  o.arm = 130;
  return o;
}
// a bright object: a disc-free rectangle of w x h pixels with top-left (x0, y0); striped if asked,
// with dark stripes of brightness `dark` (100: fully textured; 195: half textured, about 0.5)
void object(robot::Observation& o, int x0, int y0, int w, int h, bool striped, unsigned char dark = 100) {
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x)
      o.camera[y * W + x] = striped && (((x - x0) / 3 + (y - y0) / 4) % 2) ? dark : 235;
}

// the observation the robot would see next if wheels, eye, arm and gripper followed the command
void follow(robot::Observation& o, const robot::Command& c) {
  o.eye = c.eye;
  o.arm = c.arm;
  o.gripper = c.gripper;
  o.wheel_speed = c.wheel_speed;
  o.time += 0.1;
}
}  // namespace

TEST(ReentrantParams, TableHasThePaperKeysAndValidDefaults) {
  const auto& t = reentrant_param_table();
  for (const char* key : {"model.alpha", "model.beta", "model.eta", "model.epsilon", "model.reentry", "model.value_gating"})
    EXPECT_NE(t.find(key), nullptr) << key;
  const ReentrantParams p = default_reentrant_params();
  for (const auto& s : t.specs()) {
    EXPECT_EQ(s.check(t.get(p, s.key)), "") << s.key;
    EXPECT_FALSE(s.doc.empty()) << s.key;
    EXPECT_FALSE(s.unit.empty()) << s.key;
  }
  ReentrantParams q = p;
  EXPECT_NE(t.set(q, "model.beta", 1.3), "");
  EXPECT_EQ(t.set(q, "model.eta", 0.0), "");
  EXPECT_EQ(q.eta, 0.0);
  q.beta = 1.5;
  EXPECT_THROW(ReentrantModel(q, 1), std::invalid_argument);
}

TEST(ReentrantModel, FieldSizesAndConnectionCountMatchTable1) {
  const ReentrantModel m(default_reentrant_params(), 1);
  // 400 + 300 + 600 + 100 + 80 + 100 + 200 + 100 + 30 + 20 (proprioceptors) + 20
  EXPECT_EQ(m.unit_count(), 1950u);
  EXPECT_EQ(m.visual_features().size(), 100);
  EXPECT_EQ(m.haptic_features().size(), 100);
  EXPECT_EQ(m.va1().size(), 300);
  EXPECT_EQ(m.ha1().size(), 100);
  // [H]: "about 2000 units and 140'000 connections"
  EXPECT_GT(m.connection_count(), 120000u);
  EXPECT_LT(m.connection_count(), 200000u);
  ReentrantParams p = default_reentrant_params();
  p.reentry = false;
  EXPECT_EQ(ReentrantModel(p, 1).connection_count() + 20000u, m.connection_count());
}

TEST(ReentrantModel, DeterministicGivenTheSeed) {
  const ReentrantParams p = default_reentrant_params();  // with wander and noise
  ReentrantModel a(p, 42), b(p, 42), c(p, 43);
  robot::Observation o = empty_scene();
  object(o, 100, 70, 12, 10, true);
  bool differs = false;
  for (int t = 0; t < 200; ++t) {
    o.ir[2] = t > 100 ? 600 : 0;
    o.barrier = t > 140 ? 255 : 0;
    const auto ca = a.step(o), cb = b.step(o), cc = c.step(o);
    ASSERT_EQ(ca.wheel_speed, cb.wheel_speed) << t;
    ASSERT_EQ(ca.arm, cb.arm);
    ASSERT_EQ(ca.gripper, cb.gripper);
    ASSERT_EQ(ca.eye, cb.eye);
    differs |= ca.wheel_speed != cc.wheel_speed;
    follow(o, ca);
  }
  EXPECT_TRUE(differs);  // the seed matters (wander, noise)
  EXPECT_EQ(a.probe().V1H1, b.probe().V1H1);
}

TEST(ReentrantModel, StepAllocatesNothing) {
  ReentrantModel m(default_reentrant_params(), 7);
  robot::Observation o = empty_scene();
  object(o, 60, 70, 12, 10, false);
  o.ir = {0, 300, 700, 700, 300, 0, 0, 0};
  o.barrier = 255;
  o.gripper = 250;
  o.arm = 255;
  m.step(o);
  test::start_counting_allocations();
  for (int t = 0; t < 50; ++t) m.step(o);
  EXPECT_EQ(test::stop_counting_allocations(), 0);
  EXPECT_GT(m.probe().value, 0.0);  // learning ran during the counted steps
}

TEST(Reflexes, BrightSpotOnTheLeftTurnsLeftAndSaccades) {
  ReentrantModel m(quiet(), 1);
  robot::Observation o = empty_scene();
  object(o, 14, 66, 10, 10, false);  // left part of the image
  robot::Command c;
  for (int t = 0; t < 5; ++t) c = m.step(o), follow(o, c);
  EXPECT_GT(c.wheel_speed[1], c.wheel_speed[0]);  // right wheel faster: turn left
  EXPECT_GT(c.wheel_speed[0] + c.wheel_speed[1], 0);
  EXPECT_NEAR(c.eye[0], 19, 6);  // the fovea is on the spot
  EXPECT_NEAR(c.eye[1], 71, 6);
  // and mirrored
  ReentrantModel r(quiet(), 1);
  robot::Observation q = empty_scene();
  object(q, W - 24, 66, 10, 10, false);
  for (int t = 0; t < 5; ++t) c = r.step(q), follow(q, c);
  EXPECT_LT(c.wheel_speed[1], c.wheel_speed[0]);
}

TEST(Reflexes, NothingSeenDrivesStraightAhead) {
  ReentrantModel m(quiet(), 1);
  robot::Observation o = empty_scene();
  robot::Command c;
  for (int t = 0; t < 5; ++t) c = m.step(o), follow(o, c);
  EXPECT_DOUBLE_EQ(c.wheel_speed[0], c.wheel_speed[1]);
  EXPECT_NEAR(c.wheel_speed[0], quiet().v_explore, 1e-4);
  EXPECT_NEAR(c.arm, quiet().arm_up, 0.5);  // motor maps decode to within a fraction of a raw step
  EXPECT_NEAR(c.gripper, 0, 0.5);
}

TEST(Reflexes, SideContactTurnsTowardIt) {
  ReentrantModel m(quiet(), 1);
  robot::Observation o = empty_scene();
  o.ir[0] = 600;  // left side
  const auto c = m.step(o);
  EXPECT_GT(c.wheel_speed[1], c.wheel_speed[0]);
}

TEST(Reflexes, FrontContactLowersTheArmThenTheGripperClosesOnTheObject) {
  const ReentrantParams p = haptic_only();
  ReentrantModel m(p, 1);
  robot::Observation o = empty_scene();
  o.ir[2] = o.ir[3] = 700;
  robot::Command c = m.step(o);
  EXPECT_GT(c.arm, p.arm_up + 0.8 * (p.arm_down - p.arm_up));  // lowers
  EXPECT_LT(std::fabs(c.wheel_speed[0] + c.wheel_speed[1]), 0.02);  // and slows down
  // the arm comes down over the object: barrier sees it, the gripper closes
  o.arm = c.arm;
  o.barrier = 255;
  for (int t = 0; t < 3; ++t) c = m.step(o), o.gripper = c.gripper;
  EXPECT_GT(c.gripper, 240);
  // once held (barrier + gripper closed on it) and felt by the haptic feature map (~1 s), the
  // arm lifts with the gripper closed
  o.gripper = 180;  // fingers stopped by a 1.5 cm peg
  c = m.step(o);
  EXPECT_GT(c.arm, p.arm_up + 0.8 * (p.arm_down - p.arm_up));  // not at once: exploring first
  int lift_step = -1;
  for (int t = 0; t < 40 && lift_step < 0; ++t) {
    c = m.step(o);
    if (c.arm < p.arm_up + 0.2 * (p.arm_down - p.arm_up)) lift_step = t;
  }
  EXPECT_GT(lift_step, 3);
  EXPECT_LT(c.arm, p.arm_up + 0.2 * (p.arm_down - p.arm_up));
  EXPECT_GT(c.gripper, 240);
  EXPECT_GT(m.probe().value, 0.4);
}

TEST(Reflexes, StrongInhibitionOpensTheGripperAndLiftsTheArm) {
  const ReentrantParams p = quiet();
  ReentrantModel control(p, 1), inhibited(p, 1);
  inhibited.haptic_to_ha2_inh().weights().setConstant(0.1f);  // as after learning about plain objects
  robot::Observation o = empty_scene();
  o.ir[2] = o.ir[3] = 700;
  o.arm = p.arm_down;
  o.barrier = 255;
  o.gripper = 255;
  o.conductivity = 0;  // non-conductive: H1
  robot::Command cc, ci;
  for (int t = 0; t < 20; ++t) cc = control.step(o), ci = inhibited.step(o);
  EXPECT_GT(inhibited.probe().ha2_inh, 0.3);
  EXPECT_GT(cc.gripper, 240);  // without inhibition it keeps the object
  EXPECT_LT(ci.gripper, 20);   // inhibited: gripper opens
  EXPECT_LT(ci.arm, p.arm_up + 1);  // and the arm lifts
  EXPECT_LT(ci.wheel_speed[0] + ci.wheel_speed[1], 0);  // backs off
  // a conductive object does not excite H1, so the same weights leave it held
  ReentrantModel inhibited2(p, 1);
  inhibited2.haptic_to_ha2_inh().weights().setConstant(0.1f);
  o.conductivity = 255;
  for (int t = 0; t < 20; ++t) ci = inhibited2.step(o);
  EXPECT_GT(ci.gripper, 240);
}

TEST(Reflexes, LearnedVisualInhibitionTurnsAwayFromAPlainSpot) {
  const ReentrantParams p = quiet();
  ReentrantModel naive(p, 1), learned(p, 1);
  learned.visual_to_va2_inh().weights().setConstant(0.1f);
  robot::Observation o = empty_scene();
  object(o, 10, 56, 30, 30, false);  // plain, on the left, larger than the fovea
  robot::Command cn, cl;
  robot::Observation on = o, ol = o;
  for (int t = 0; t < 15; ++t) cn = naive.step(on), follow(on, cn), cl = learned.step(ol), follow(ol, cl);
  EXPECT_GT(learned.probe().v1, 0.3);
  EXPECT_GT(cn.wheel_speed[1], cn.wheel_speed[0]);  // naive: toward
  EXPECT_LT(cl.wheel_speed[1], cl.wheel_speed[0]);  // learned: away
  EXPECT_LT(learned.probe().va1_peak, 0);
}

TEST(Reflexes, TheSkinPullsTheEyeOntoTheObjectItReports) {
  // a bright object on the left and a dimmer one on the right, both low in the image (near)
  robot::Observation o = empty_scene();
  object(o, 20, 80, 12, 12, false);
  for (int y = 80; y < 92; ++y)
    for (int x = W - 32; x < W - 20; ++x) o.camera[y * W + x] = 120;
  ReentrantParams p = quiet();
  EXPECT_NEAR(ReentrantModel(p, 1).step(o).eye[0], 26, 8);  // nothing felt: the brighter spot
  o.ir[4] = 800;                                            // the right diagonal sensor reports an object
  EXPECT_NEAR(ReentrantModel(p, 1).step(o).eye[0], W - 26, 8);  // the eye goes where the skin feels
  p.skin_eye_gain = 0;
  EXPECT_NEAR(ReentrantModel(p, 1).step(o).eye[0], 26, 8);  // (without the pull: the brighter spot)
  p.skin_eye_gain = 10;
  o.ir[4] = 0, o.ir[1] = 800;                                   // the left diagonal: back to the left
  EXPECT_NEAR(ReentrantModel(p, 1).step(o).eye[0], 26, 8);
}

TEST(Reflexes, NearAndFarCountFromTheCamerasHorizonRow) {
  // a spot at rows 40-52 straight ahead: above a centred lens's horizon (60) it is far and approached
  // fast; 30-42 rows below a low horizon (10) it is near: slow, and the skin pulls the eye onto it
  robot::Observation o = empty_scene();
  object(o, 20, 40, 12, 12, false);                                      // bright, on the left
  for (int y = 40; y < 52; ++y)
    for (int x = W - 32; x < W - 20; ++x) o.camera[y * W + x] = 120;      // dimmer, on the right
  ReentrantParams centred = quiet(), low = quiet();
  centred.horizon_row = 60, low.horizon_row = 10;
  o.ir[4] = 800;  // the right diagonal sensor reports an object
  EXPECT_NEAR(ReentrantModel(centred, 1).step(o).eye[0], 26, 8);     // far cells: no pull
  EXPECT_NEAR(ReentrantModel(low, 1).step(o).eye[0], W - 26, 8);     // near cells: the pull wins
  o.ir[4] = 0;
  const auto speed = [&](const ReentrantParams& p) {
    robot::Command c;
    robot::Observation s = empty_scene();
    object(s, 74, 40, 12, 12, false);  // straight ahead
    ReentrantModel m(p, 1);
    for (int t = 0; t < 5; ++t) c = m.step(s), follow(s, c);
    return 0.5 * (c.wheel_speed[0] + c.wheel_speed[1]);
  };
  EXPECT_GT(speed(centred), 2 * speed(low));
  EXPECT_GT(speed(low), 0);
}

TEST(Reflexes, TheFocusGateLowersTheArmOnlyOnAFocusedNearObject) {
  ReentrantParams p = quiet();
  p.focus_memory = 0.97;
  const double span = p.arm_down - p.arm_up;
  auto lowering = [&](ReentrantModel& m, bool seen) {
    // a plain object first far (at the horizon, camera.horizon_row), then near (low in the image)
    // and touching the front
    robot::Observation o = empty_scene();
    if (seen) object(o, 70, static_cast<int>(p.horizon_row) - 8, 20, 8, false);
    robot::Command c;
    for (int t = 0; t < 15; ++t) c = m.step(o), o.eye = c.eye;
    o = empty_scene();
    if (seen) object(o, 60, 80, 40, 40, false);
    o.ir[2] = o.ir[3] = 700;
    for (int t = 0; t < 10; ++t) c = m.step(o), o.eye = c.eye, o.arm = c.arm;
    return (c.arm - p.arm_up) / span;
  };
  ReentrantModel unseen(p, 1), naive(p, 1), learned(p, 1);
  learned.visual_to_va2_inh().weights().setConstant(0.1f);  // as after learning about plain objects
  EXPECT_LT(lowering(unseen, false), 0.05);  // touched but never focused: the arm stays up
  EXPECT_GT(lowering(naive, true), 0.8);     // focused: explored
  EXPECT_LT(lowering(learned, true), 0.05);  // focused but kept suppressed: left alone
  EXPECT_GT(learned.probe().v1, 0.3);        // (the fovea codes it as plain)
}

TEST(Reflexes, EmptyGraspAtAWallEndsInBackingOff) {
  const ReentrantParams p = quiet();
  ReentrantModel m(p, 1);
  robot::Observation o = empty_scene();
  o.ir = {0, 400, 800, 800, 400, 0, 0, 0};  // wall ahead, nothing enters the gripper
  robot::Command c;
  bool backed = false;
  for (int t = 0; t < 60; ++t) {
    c = m.step(o);
    // the wall stops the lowering arm (measured in the world: stalled at raw ~147 with the body
    // ~40 mm from the wall); the fingers close on nothing
    o.arm = std::min(c.arm, 147.0), o.gripper = c.gripper;
    backed |= c.wheel_speed[0] + c.wheel_speed[1] < -0.02 && c.arm < p.arm_up + 1;
  }
  EXPECT_TRUE(backed);
}

// a wall ahead that the arm cannot reach down to (it stays up): the empty-grasp inhibition holds;
// with model.held_turn_after the robot turns on the spot once it has held that long, for
// held_turn_time, then drives as before; off (0), it never turns on the spot
TEST(Reflexes, AHeldInhibitionTurnsTheRobotOnTheSpotOnlyIfAsked) {
  auto run = [](double after, std::vector<int>& turning_steps, long& first_held) {
    ReentrantParams p = quiet();
    p.held_turn_after = after, p.held_turn_rate = 1.5, p.held_turn_time = 2.0;
    ReentrantModel m(p, 1);
    robot::Observation o = empty_scene();
    o.ir = {0, 400, 800, 800, 400, 0, 0, 0};
    first_held = -1;
    for (int t = 0; t < 300; ++t) {
      const auto c = m.step(o);
      o.arm = p.arm_up, o.gripper = c.gripper;  // the arm stays up
      if (first_held < 0 && m.probe().frustration > p.frustration_threshold) first_held = t;
      const double turn = 1.5 * p.wheel_base / 2;
      if (std::fabs(c.wheel_speed[0] + c.wheel_speed[1]) < 1e-12 && std::fabs(std::fabs(c.wheel_speed[0]) - turn) < 1e-12)
        turning_steps.push_back(t);
    }
  };
  std::vector<int> turning, off;
  long held = -1, held_off = -1;
  run(5.0, turning, held);
  ASSERT_GE(held, 0);
  ASSERT_EQ(turning.size(), 20u * (turning.size() / 20));  // whole turns of 20 steps
  ASSERT_FALSE(turning.empty());
  EXPECT_EQ(turning.front(), held + 49);  // the 50th held step: 5 s
  EXPECT_EQ(turning[19], turning.front() + 19);
  run(0.0, off, held_off);
  EXPECT_EQ(held_off, held);
  EXPECT_TRUE(off.empty());
}

TEST(Reflexes, EmptyGraspNeedsAGraspThatFoundNothing) {
  const ReentrantParams p = haptic_only();
  // a normal grasp: the arm comes down over the object, the barrier sees it, the fingers stop on
  // it; then the object is taken out of the closed gripper (as the harness does): no empty grasp
  ReentrantModel m(p, 1);
  robot::Observation o = empty_scene();
  o.ir[2] = o.ir[3] = 600;
  robot::Command c;
  for (int t = 0; t < 30; ++t) {
    c = m.step(o);
    o.arm = c.arm;
    o.barrier = o.arm > p.arm_up + 0.8 * (p.arm_down - p.arm_up) ? 255 : 0;
    o.gripper = std::min(c.gripper, 176.0);  // fingers stopped by a 1.5 cm peg
    EXPECT_LT(m.probe().frustration, p.frustration_threshold) << t;
  }
  o.barrier = 0, o.ir[2] = o.ir[3] = 0;  // taken out: gripper still closed, arm still low
  for (int t = 0; t < 10; ++t) {
    c = m.step(o);
    o.arm = c.arm, o.gripper = c.gripper;
    EXPECT_LT(m.probe().frustration, p.frustration_threshold) << t;
  }
  // a missed object: the arm comes down, the fingers close on nothing -> the loop breaks
  ReentrantModel miss(p, 1);
  robot::Observation q = empty_scene();
  q.ir[2] = q.ir[3] = 600;
  bool broke = false;
  for (int t = 0; t < 40 && !broke; ++t) {
    c = miss.step(q);
    q.arm = c.arm, q.gripper = c.gripper;
    broke = miss.probe().frustration > p.frustration_threshold;
  }
  EXPECT_TRUE(broke);
}

TEST(Learning, OnlyWithValueAndSwitchable) {
  ReentrantParams p = quiet();
  ReentrantModel m(p, 1);
  robot::Observation o = empty_scene();
  object(o, 70, 60, 20, 20, false);
  const double w0 = m.probe().V1_VA2inh;
  for (int t = 0; t < 50; ++t) follow(o, m.step(o));
  EXPECT_EQ(m.probe().value, 0.0);
  EXPECT_EQ(m.probe().V1_VA2inh, w0);  // seen but not explored: nothing learned
  // value_gating = false: learns from sight alone
  p.value_gating = false;
  ReentrantModel g(p, 1);
  robot::Observation og = empty_scene();
  object(og, 70, 60, 20, 20, false);
  for (int t = 0; t < 50; ++t) follow(og, g.step(og));
  EXPECT_GT(g.probe().V1_VA2inh, 2 * w0);
  // holding a plain object: H1 <-> V1 and H1 -> HA2inh grow, the crossed weights do not
  ReentrantModel h(quiet(), 1);
  robot::Observation oh = empty_scene();
  object(oh, 70, 60, 20, 20, false);
  oh.barrier = 255, oh.gripper = 200, oh.arm = 255;
  for (int t = 0; t < 200; ++t) h.step(oh), oh.eye = {80, 70};
  EXPECT_GT(h.probe().value, 0.4);
  EXPECT_GT(h.probe().H1_HA2inh, 2 * w0);
  EXPECT_GT(h.probe().H1V1, 2 * h.probe().H9V1);
  EXPECT_GT(h.probe().V1H1, 2 * h.probe().V9H1);
  EXPECT_GT(h.probe().H1V1, quiet().w0_reentry);
  // eta = 0: nothing grows
  ReentrantParams z = quiet();
  z.eta = 0;
  ReentrantModel e(z, 1);
  for (int t = 0; t < 200; ++t) e.step(oh);
  EXPECT_LE(e.probe().H1_HA2inh, w0);
}

TEST(Learning, AHalfTexturedViewLeavesThePlainSuppressionAlone) {
  // holding a conductive object while the fovea sees it only half textured (as a lifted striped
  // peg, partly out of view): with every area projecting (attention_areas 5) the middle areas
  // drive VA2's inhibitory population while V1 is silent, and Eq. 3's decay erodes the learned
  // V1 -> VA2inh weights; with areas 1-3 / 8-10 only (the default) they stay
  auto after_hold = [](int areas) {
    ReentrantParams p = quiet();
    p.attention_areas = areas;
    ReentrantModel m(p, 1);
    m.visual_to_va2_inh().weights().setConstant(0.05f);  // as after learning about plain objects
    robot::Observation o = empty_scene();
    object(o, 70, 60, 20, 20, true, 195);  // half textured: the code's middle areas
    o.barrier = 255, o.gripper = 200, o.arm = 255, o.conductivity = 255;
    for (int t = 0; t < 30; ++t) follow(o, m.step(o)), o.arm = 255, o.gripper = 200;
    EXPECT_NEAR(m.probe().texture, 0.5, 0.15);
    EXPECT_GT(m.probe().value, 0.9);
    return m.probe().V1_VA2inh;
  };
  EXPECT_LT(after_hold(5), 0.01);    // (measured 0.002)
  EXPECT_GT(after_hold(3), 0.0499);  // (measured 0.05000)
}

TEST(Reflexes, WhileTheArmExploresTheEyeStaysOnTheAttendedObject) {
  auto eye_after = [](bool eye_hold, int arm) {
    ReentrantParams p = quiet();
    p.eye_hold = eye_hold;
    ReentrantModel m(p, 1);
    robot::Observation o = empty_scene();
    object(o, 20, 80, 12, 12, false);  // attended on the left
    o.arm = arm, o.barrier = 255, o.gripper = 200;
    for (int t = 0; t < 5; ++t) o.eye = m.step(o).eye;
    o = empty_scene();  // it leaves the view; another object appears on the right
    object(o, W - 32, 80, 12, 12, false);
    o.arm = arm, o.barrier = 255, o.gripper = 200;
    return m.step(o).eye[0];
  };
  EXPECT_NEAR(eye_after(true, 255), 26, 8);      // arm down: no saccade
  EXPECT_NEAR(eye_after(false, 255), W - 26, 8);  // (without the hold: onto the new object)
  EXPECT_NEAR(eye_after(true, 130), W - 26, 8);   // arm up: the eye moves on
}
