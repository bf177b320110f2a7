// tests/smm/smm_test.cpp: unit tests of the [S] model: parameter table, processes in isolation,
// superposition ([S] Eq. 1), the SMM ([S] Eq. 3 + Kohonen), the association rule ([S] Eq. 4),
// the grasp movement against a scripted plant, determinism.
#include "models/smm/smm_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

using namespace categorize;
using namespace categorize::smm;

namespace {

SmmParams defaults() { return smm_param_table().defaults(); }

Proximity prox(std::initializer_list<double> v) {
  Proximity x{};
  int i = 0;
  for (double d : v) x[i++] = d;
  return x;
}

robot::Observation obs_with_ir(std::initializer_list<double> raw) {
  robot::Observation o;
  int i = 0;
  for (double d : raw) o.ir[i++] = d;
  o.arm = 128;
  return o;
}

double turn_of(const Wheels& w) { return w.right - w.left; }  // > 0: turning left

}  // namespace

// ---------------------------------------------------------------- parameters

TEST(SmmParams, DefaultsAreValidAndAllKeysArePrefixed) {
  const SmmParams p = defaults();
  EXPECT_EQ(validate(p), "");
  for (const auto& s : smm_param_table().specs()) {
    EXPECT_EQ(s.key.rfind("model.", 0), 0u) << s.key;
    EXPECT_FALSE(s.doc.empty()) << s.key;
    EXPECT_FALSE(s.unit.empty()) << s.key;
  }
  ASSERT_NE(smm_param_table().find("model.eta"), nullptr);
  ASSERT_NE(smm_param_table().find("model.epsilon"), nullptr);
  ASSERT_NE(smm_param_table().find("model.smm_beta"), nullptr);
}

TEST(SmmParams, ValidateReportsEveryProblem) {
  SmmParams p = defaults();
  p.smm_beta = 1.5;
  p.som_radius_final = 10;
  const std::string problems = validate(p);
  EXPECT_NE(problems.find("model.smm_beta = 1.5"), std::string::npos) << problems;
  EXPECT_NE(problems.find("model.som_radius_final"), std::string::npos) << problems;
}

// ---------------------------------------------------------------- processes in isolation

TEST(Processes, MoveForwardDrivesStraightAtTheDefaultSpeed) {
  const SmmParams p = defaults();
  const Wheels w = move_forward(p);
  EXPECT_EQ(w.left, p.forward_speed);
  EXPECT_EQ(w.right, p.forward_speed);
}

TEST(Processes, ObstacleOnTheRightTurnsLeftAndGrowsWithProximity) {
  const SmmParams p = defaults();
  const Wheels near = avoid_obstacle(p, prox({0, 0, 0, 0.6, 0.8, 0.2}));
  const Wheels far = avoid_obstacle(p, prox({0, 0, 0, 0.2, 0.3, 0.1}));
  // turn left, away from it: right wheel faster (the paper's "left speed up" would steer into it)
  EXPECT_GT(near.right, near.left);
  EXPECT_GT(turn_of(far), 0.0);
  EXPECT_GT(turn_of(near), turn_of(far));  // grows with proximity
  const Wheels mirror = avoid_obstacle(p, prox({0.2, 0.8, 0.6, 0, 0, 0}));
  EXPECT_GT(mirror.left, mirror.right);  // obstacle left -> turn right
  EXPECT_NEAR(turn_of(mirror), -turn_of(near), 1e-12);
  const Wheels none = avoid_obstacle(p, prox({}));
  EXPECT_EQ(none.left, 0.0);
  EXPECT_EQ(none.right, 0.0);
}

TEST(Processes, HeadOnObstacleStillTurns) {
  const SmmParams p = defaults();
  const Wheels w = avoid_obstacle(p, prox({0, 0, 0.7, 0.7, 0, 0}));
  EXPECT_GT(turn_of(w), 0.0);        // the tie-break turns left
  EXPECT_LT(w.left + w.right, 0.0);  // and brakes
}

TEST(Processes, LateralContactIsHeldAtTheSetpoint) {
  const SmmParams p = defaults();
  double cl = 0, cr = 0;
  update_contact(p, prox({0.1, 0, 0, 0, 0, 0}), cl, cr);
  EXPECT_EQ(cl, 1.0);
  EXPECT_EQ(cr, 0.0);
  // weaker than the setpoint: turn towards the object (left)
  EXPECT_GT(turn_of(turn_towards_object(p, prox({0.1}), cl, cr)), 0.0);
  // stronger than the setpoint: turn away
  EXPECT_LT(turn_of(turn_towards_object(p, prox({0.6}), cl, cr)), 0.0);
  // just lost: the trace keeps turning towards the side it was on
  update_contact(p, prox({}), cl, cr);
  EXPECT_DOUBLE_EQ(cl, p.turn_memory);
  EXPECT_GT(turn_of(turn_towards_object(p, prox({}), cl, cr)), 0.0);
  // a right contact turns right
  double cl2 = 0, cr2 = 0;
  update_contact(p, prox({0, 0, 0, 0, 0, 0.1}), cl2, cr2);
  EXPECT_LT(turn_of(turn_towards_object(p, prox({0, 0, 0, 0, 0, 0.1}), cl2, cr2)), 0.0);
  // nothing ever seen: no output
  double c0 = 0, c1 = 0;
  update_contact(p, prox({}), c0, c1);
  EXPECT_EQ(turn_of(turn_towards_object(p, prox({}), c0, c1)), 0.0);
}

TEST(Processes, DiagonalWeightHoldsTheLargerOfLateralAndDiagonal) {
  SmmParams p = defaults();
  Proximity x{};
  x[0] = 0.1;  // lateral below the setpoint, diagonal far above it: the peg slipped forward
  x[1] = 0.8;
  p.turn_diagonal_weight = 0;
  const Wheels lateral_only = turn_towards_object(p, x, 1.0, 0.0);
  EXPECT_GT(lateral_only.right - lateral_only.left, 0);  // turns further towards the left side
  p.turn_diagonal_weight = 1;
  const Wheels with_diagonal = turn_towards_object(p, x, 1.0, 0.0);
  EXPECT_LT(with_diagonal.right - with_diagonal.left, 0);  // turns away: the held reading is 0.8
}

TEST(Processes, FrontSensorInhibitsTurningInNotTurningAway) {
  SmmParams p = defaults();
  ASSERT_GT(p.turn_in_front_inhibition, 0);
  Proximity x{};
  x[0] = 0.1;  // contact on the left, below the setpoint: turn in (left)
  const double free_turn = turn_of(turn_towards_object(p, x, 1.0, 0.0));
  EXPECT_GT(free_turn, 0.0);
  x[2] = 0.5 / p.turn_in_front_inhibition;  // the peg half-way onto that side's front sensor
  EXPECT_NEAR(turn_of(turn_towards_object(p, x, 1.0, 0.0)), 0.5 * free_turn, 1e-12);
  x[2] = 1.0 / p.turn_in_front_inhibition;  // fully ahead: no turning in (the parked balance)
  EXPECT_EQ(turn_of(turn_towards_object(p, x, 1.0, 0.0)), 0.0);
  x[3] = 0.9;  // the other side's front sensor does not inhibit the left side's turn
  x[2] = 0;
  EXPECT_DOUBLE_EQ(turn_of(turn_towards_object(p, x, 1.0, 0.0)), free_turn);
  Proximity close{};
  close[0] = 0.6;  // too close: turning away is not inhibited by the front sensor
  const double away = turn_of(turn_towards_object(p, close, 1.0, 0.0));
  close[2] = 0.9;
  EXPECT_LT(away, 0.0);
  EXPECT_DOUBLE_EQ(turn_of(turn_towards_object(p, close, 1.0, 0.0)), away);
  p.turn_in_front_inhibition = 0;  // off: the front sensor plays no part
  x[2] = 1.0;
  x[3] = 0;
  EXPECT_DOUBLE_EQ(turn_of(turn_towards_object(p, x, 1.0, 0.0)), free_turn);
}

TEST(Processes, LeaveTurnsAwayFromTheContact) {
  const SmmParams p = defaults();
  EXPECT_LT(turn_of(leave_object(p, 1.0, 1.0, 0.0)), 0.0);  // contact left -> turn right
  EXPECT_GT(turn_of(leave_object(p, 1.0, 0.0, 1.0)), 0.0);
  EXPECT_EQ(turn_of(leave_object(p, 0.0, 1.0, 0.0)), 0.0);  // no drive, no influence
}

TEST(Processes, BringToNestTurnsTowardsTheLight) {
  const SmmParams p = defaults();
  Light left{}, right{};
  left[0] = 0.9;
  left[1] = 0.6;
  left[2] = 0.3;
  right[5] = 0.9;
  right[4] = 0.6;
  right[3] = 0.3;
  for (int i = 0; i < 8; ++i) {
    left[i] += 0.05;
    right[i] += 0.05;
  }
  EXPECT_GT(turn_of(bring_to_nest(p, left, 1.0)), 0.0);
  EXPECT_LT(turn_of(bring_to_nest(p, right, 1.0)), 0.0);
  // activity scales the influence
  EXPECT_NEAR(turn_of(bring_to_nest(p, left, 0.1)), 0.1 * turn_of(bring_to_nest(p, left, 1.0)), 1e-12);
}

// ---------------------------------------------------------------- SMM input

// DEVIATION model.smm_omega_average: the map sees the 8 IR values and the mean of the last
// smm_history angular velocities (false: the paper's 10-dimensional vector)
TEST(SmmModel, MapInputIsIrAndTheMeanAngularVelocity) {
  for (bool average : {true, false}) {
    SmmParams p = defaults();
    p.smm_omega_average = average;
    SmmModel m(p, 7);
    ASSERT_EQ(m.input().size(), robot::kIrCount + (average ? 1 : p.smm_history));
    Rng rng(3);
    std::vector<double> omega;
    robot::Observation o;
    for (int t = 0; t < 15; ++t) {
      o = obs_with_ir({rng.uniform(0, 600), rng.uniform(0, 600), 0, 0, 0, rng.uniform(0, 600)});
      const robot::Command c = m.step(o);
      omega.push_back(c.wheel_speed[0] - c.wheel_speed[1]);
    }
    EXPECT_FLOAT_EQ(m.input()[0], static_cast<float>(o.ir[0] / p.smm_ir_scale));
    // the input of the last step holds the omegas of the 10 steps before it
    double mean = 0;
    for (int k = 0; k < p.smm_history; ++k) mean += omega[omega.size() - 2 - k] / p.smm_history;
    if (average)
      EXPECT_NEAR(m.input()[robot::kIrCount], mean / p.smm_omega_scale, 1e-5);
    else
      EXPECT_NEAR(m.input()[robot::kIrCount], omega[omega.size() - 2] / p.smm_omega_scale, 1e-5);
  }
}

// ---------------------------------------------------------------- superposition, [S] Eq. 1

TEST(SmmModel, WheelCommandIsTheSumOfAllProcessOutputs) {
  SmmModel m(defaults(), 7);
  Rng rng(3);
  for (int t = 0; t < 300; ++t) {
    robot::Observation o;
    for (auto& r : o.ir) r = rng.bernoulli(0.5) ? rng.uniform(0, 1023) : 0;
    for (auto& a : o.ambient) a = rng.uniform(50, 1000);
    o.arm = 128;
    const robot::Command c = m.step(o);
    const ProcessOutputs& out = m.outputs();
    const Wheels s = out.sum();
    EXPECT_DOUBLE_EQ(c.wheel_speed[0], s.left);
    EXPECT_DOUBLE_EQ(c.wheel_speed[1], s.right);
    EXPECT_DOUBLE_EQ(c.wheel_speed[0], out.forward.left + out.avoid.left + out.leave.left + out.turn.left +
                                           out.nest.left + out.grasp.left);
  }
}

TEST(SmmModel, FreeSpaceDrivesStraightAhead) {
  SmmModel m(defaults(), 1);
  const robot::Command c = m.step(obs_with_ir({}));
  EXPECT_NEAR(c.wheel_speed[0], defaults().forward_speed, 1e-6);
  EXPECT_NEAR(c.wheel_speed[1], defaults().forward_speed, 1e-6);
  EXPECT_EQ(c.arm, defaults().arm_up);
  EXPECT_EQ(c.gripper, 0.0);
}

TEST(SmmModel, ObstacleOnTheRightMakesTheRobotTurnLeft) {
  SmmModel m(defaults(), 1);
  const robot::Command c = m.step(obs_with_ir({0, 0, 0, 600, 800, 0}));
  EXPECT_GT(c.wheel_speed[1], c.wheel_speed[0]);
}

// ---------------------------------------------------------------- moving along / circling

// A unicycle with the world's IR law (1023 (1 - d/range)^2 along 8 sensor axes, 5-beam cone) and one
// peg: the turn-towards and avoid processes together must keep a lateral sensor on (circling).
namespace {
struct Toy {
  double x = 0, y = 0, heading = 0;    // robot centre, m / rad
  double px = 0, py = 0, pr = 0.0075;  // peg
  static constexpr double kBody = 0.0275, kRange = 0.04, kBase = 0.053;

  robot::Observation observe() const {
    robot::Observation o;
    o.arm = 128;
    for (int i = 0; i < 8; ++i) {
      double best = 0;
      for (int k = -2; k <= 2; ++k) {
        const double ang = heading + kSensorBearing[i] + k * 0.15;
        const double sx = x + kBody * std::cos(heading + kSensorBearing[i]);
        const double sy = y + kBody * std::sin(heading + kSensorBearing[i]);
        const double dx = std::cos(ang), dy = std::sin(ang);
        // ray-circle
        const double fx = sx - px, fy = sy - py;
        const double b = fx * dx + fy * dy, c = fx * fx + fy * fy - pr * pr;
        const double disc = b * b - c;
        if (disc < 0) continue;
        const double t = -b - std::sqrt(disc);
        if (t < 0 || t > kRange) continue;
        const double wk = k == 0 ? 1.0 : (std::abs(k) == 1 ? 0.8 : 0.5);
        best = std::max(best, wk * std::pow(1 - t / kRange, 2.0));
      }
      o.ir[i] = 1023 * best;
    }
    return o;
  }
  void move(const robot::Command& c, double dt) {
    const double v = 0.5 * (c.wheel_speed[0] + c.wheel_speed[1]);
    const double w = (c.wheel_speed[1] - c.wheel_speed[0]) / kBase;
    heading += w * dt;
    x += v * std::cos(heading) * dt;
    y += v * std::sin(heading) * dt;
  }
  double gap() const { return std::hypot(x - px, y - py) - kBody - pr; }
};
}  // namespace

TEST(SmmModel, LateralContactMakesTheRobotCircleThePeg) {
  SmmParams p = defaults();
  p.bias_rate = 0;  // no grasp: watch the moving-along alone
  for (double radius : {0.0075, 0.015}) {
    for (int side : {+1, -1}) {
      SmmModel m(p, 5);
      Toy toy;
      toy.pr = radius;
      toy.px = 0;
      toy.py = side * (Toy::kBody + radius + 0.015);  // peg beside the robot, lateral sensor on
      double turned = 0, last = toy.heading;
      int on = 0;
      // 90 s: with the defaults the robot moves along a peg at ~0.01-0.015 m/s (forward_speed 0.03
      // minus turn_slowdown 0.02), ~25-40 s a round (at 0.04 / 0.01 two rounds took < 30 s)
      constexpr int kSteps = 900;
      for (int t = 0; t < kSteps; ++t) {
        const robot::Observation o = toy.observe();
        if (o.ir[side > 0 ? 0 : 5] > 20) ++on;
        toy.move(m.step(o), 0.1);
        turned += toy.heading - last;
        last = toy.heading;
        ASSERT_GT(toy.gap(), 0.0) << "hit the peg at step " << t;
      }
      EXPECT_GT(on, kSteps * 4 / 5) << "radius " << radius << " side " << side;  // lateral sensor kept on
      EXPECT_GT(side * turned, 2 * 6.283) << "radius " << radius;     // went round more than twice
      EXPECT_LT(toy.gap(), 0.04);
    }
  }
}

// ---------------------------------------------------------------- SMM: Kohonen and [S] Eq. 3

namespace {
SensoryMotorMap small_map(float beta = 0.8f) {
  SomParams sp;
  sp.rows = 5;
  sp.cols = 5;
  sp.dim = 3;
  sp.beta = beta;
  sp.rate = 0.5f;
  sp.rate_final = 0.5f;
  sp.radius = 1.0f;
  sp.radius_final = 1.0f;
  Rng rng(11);
  return SensoryMotorMap(sp, Eigen::VectorXf::Zero(3), Eigen::VectorXf::Ones(3), rng);
}
float dist(const SensoryMotorMap& m, int i, const Eigen::VectorXf& in) { return (m.weights().col(i) - in).norm(); }
}  // namespace

TEST(SensoryMotorMap, KohonenMovesTheWinnerTowardTheInputAndNeighboursLess) {
  SensoryMotorMap m = small_map();
  Eigen::VectorXf in(3);
  in << 2.0f, -1.0f, 0.5f;                  // far from all weights: every unit moves visibly
  const int winner = 12;                    // centre of the 5x5 grid
  const int at1 = 13, at2 = 14, diag = 18;  // grid distance 1, 2, sqrt 2
  const float d0 = dist(m, winner, in), d1 = dist(m, at1, in), d2 = dist(m, at2, in), dd = dist(m, diag, in);
  m.learn(in, winner, 1.0f);
  const float r0 = 1 - dist(m, winner, in) / d0;  // fraction of the way moved
  const float r1 = 1 - dist(m, at1, in) / d1;
  const float r2 = 1 - dist(m, at2, in) / d2;
  const float rd = 1 - dist(m, diag, in) / dd;
  EXPECT_NEAR(r0, 0.5f, 1e-5);                    // alpha h(0) = 0.5
  EXPECT_NEAR(r1, 0.5f * std::exp(-0.5f), 1e-5);  // alpha exp(-1/(2 sigma^2))
  EXPECT_NEAR(rd, 0.5f * std::exp(-1.0f), 1e-5);
  EXPECT_NEAR(r2, 0.5f * std::exp(-2.0f), 1e-5);
  EXPECT_GT(r0, r1);
  EXPECT_GT(r1, rd);
  EXPECT_GT(rd, r2);
}

TEST(SensoryMotorMap, GainZeroLeavesTheWeights) {
  SensoryMotorMap m = small_map();
  const Eigen::MatrixXf before = m.weights();
  m.learn(Eigen::VectorXf::Ones(3), 3, 0.0f);
  EXPECT_EQ((m.weights() - before).norm(), 0.0f);
}

TEST(SensoryMotorMap, RepeatedInputIsLearnedAndWins) {
  SensoryMotorMap m = small_map();
  Eigen::VectorXf in(3);
  in << 0.9f, 0.1f, 0.4f;
  int winner = m.activate(in);
  for (int t = 0; t < 50; ++t) {
    m.learn(in, winner, 1.0f);
    winner = m.activate(in);
  }
  EXPECT_LT(dist(m, winner, in), 1e-3f);
}

TEST(SensoryMotorMap, LeakyActivationConvergesToGaussianOverOneMinusBeta) {
  for (float beta : {0.3f, 0.8f, 0.95f}) {
    SensoryMotorMap m = small_map(beta);
    Eigen::VectorXf in(3);
    in << 0.2f, 0.7f, 0.5f;
    for (int t = 0; t < 600; ++t) m.activate(in);
    for (int i = 0; i < m.units(); ++i) {
      const float g = std::exp(-0.5f * (m.weights().col(i) - in).squaredNorm());
      EXPECT_NEAR(m.activation()[i], g / (1 - beta), 1e-3f * g / (1 - beta)) << "beta " << beta;
      EXPECT_NEAR(m.normalized()[i], g, 1e-3f);
    }
  }
}

TEST(SensoryMotorMap, LeakyActivationFollowsTheRecursion) {
  SensoryMotorMap m = small_map(0.5f);
  Eigen::VectorXf a(3), b(3);
  a << 0, 0, 0;
  b << 1, 1, 1;
  m.activate(a);
  const float after_a = m.activation()[0];
  m.activate(b);
  const float ga = std::exp(-0.5f * (m.weights().col(0) - a).squaredNorm());
  const float gb = std::exp(-0.5f * (m.weights().col(0) - b).squaredNorm());
  EXPECT_NEAR(after_a, ga, 1e-6f);
  EXPECT_NEAR(m.activation()[0], 0.5f * ga + gb, 1e-6f);
}

// ---------------------------------------------------------------- [S] Eq. 4

TEST(Association, GrowsWhenValueQAndActivityArePositive) {
  Eigen::VectorXf w = Eigen::VectorXf::Zero(1), a = Eigen::VectorXf::Constant(1, 0.8f);
  association_update(1.0f, 1.0f, a, w, 0.1f, 0.02f);
  EXPECT_NEAR(w[0], 0.1f * 1.0f * 0.8f, 1e-7f);
}

TEST(Association, ForgetsWhenEitherSideIsSilent) {
  const float w0 = 0.5f;
  Eigen::VectorXf w = Eigen::VectorXf::Constant(1, w0);
  Eigen::VectorXf silent = Eigen::VectorXf::Zero(1), active = Eigen::VectorXf::Constant(1, 0.8f);
  // postsynaptic Q active, presynaptic a_j silent: dw = -v eps Q w
  association_update(1.0f, 1.0f, silent, w, 0.1f, 0.02f);
  EXPECT_NEAR(w[0], w0 - 0.02f * 1.0f * w0, 1e-7f);
  // presynaptic active, Q silent: dw = -v eps a w
  w[0] = w0;
  association_update(1.0f, 0.0f, active, w, 0.1f, 0.02f);
  EXPECT_NEAR(w[0], w0 - 0.02f * 0.8f * w0, 1e-7f);
  // standard (postsynaptic-only) forgetting would leave this unchanged: bidirectional
  EXPECT_LT(w[0], w0);
}

TEST(Association, NoChangeWithoutValue) {
  Eigen::VectorXf w = Eigen::VectorXf::Constant(3, 0.3f), a = Eigen::VectorXf::Constant(3, 0.9f);
  association_update(0.0f, 1.0f, a, w, 0.1f, 0.02f);
  EXPECT_EQ(w[0], 0.3f);
  EXPECT_EQ(w[2], 0.3f);
}

TEST(Association, SettlesAtTheBoundedFixedPoint) {
  Eigen::VectorXf w = Eigen::VectorXf::Zero(1), a = Eigen::VectorXf::Constant(1, 0.6f);
  for (int t = 0; t < 5000; ++t) association_update(1.0f, 0.9f, a, w, 0.05f, 0.02f);
  EXPECT_NEAR(w[0], 0.05f * 0.9f * 0.6f / (0.02f * (0.9f + 0.6f)), 1e-4f);  // eta Q a / (eps (Q + a))
}

// ---------------------------------------------------------------- grasp movement (scripted plant)

namespace {
// Circling a peg on the right, then whatever the grasp movement asks: the arm and gripper follow
// their targets, the barrier sees the peg once the gripper is down and the robot has crept; the
// weight reads high only if `liftable` and the arm is up with the gripper closed.
struct Plant {
  bool liftable = true;
  bool removed = false;
  double arm = 128, gripper = 0;
  int crept = 0;
  robot::Observation observe(const SmmModel& m) const {
    robot::Observation o;
    const bool program = m.phase() != GraspPhase::free;
    o.ir = {0, 0, program ? 400.0 : 0.0, program ? 400.0 : 0.0, 0, program ? 0.0 : 100.0, 0, 0};
    o.arm = arm;
    o.gripper = gripper;
    const bool in_fingers = !removed && crept > 2 && (arm > 240 || gripper > 200);
    o.barrier = in_fingers ? 255 : 0;
    const bool lifted = liftable && !removed && gripper > 200 && arm < 140 && crept > 2;
    o.weight = lifted ? 150 : 0;
    if (!liftable && gripper > 200) o.arm = std::max(arm, 245.0);  // too heavy: stays down
    return o;
  }
  void apply(const robot::Command& c, const SmmModel& m) {
    arm += std::clamp(c.arm - arm, -25.0, 25.0);
    gripper += std::clamp(c.gripper - gripper, -60.0, 60.0);
    if (!liftable && gripper > 200) arm = std::max(arm, 245.0);
    if (m.phase() == GraspPhase::creep) ++crept;
  }
};

struct PlantRun {
  int first_grasp = -1, carry = -1, free_again = -1;
  double max_fail = 0, max_avoid = 0;
};

PlantRun run_plant(SmmModel& m, Plant& plant, int steps, bool stop_when_free_again = false,
                   int remove_after_carry = 20) {
  PlantRun r;
  int carried = 0;
  for (int t = 0; t < steps; ++t) {
    const robot::Command c = m.step(plant.observe(m));
    plant.apply(c, m);
    if (m.probe().grasping && r.first_grasp < 0) r.first_grasp = t;
    if (m.phase() == GraspPhase::carry) {
      if (r.carry < 0) r.carry = t;
      if (++carried == remove_after_carry) plant.removed = true;
    }
    if (r.first_grasp >= 0 && m.phase() == GraspPhase::free && r.free_again < 0) {
      r.free_again = t;
      if (stop_when_free_again) break;
    }
    r.max_fail = std::max(r.max_fail, m.probe().fail_value);
    r.max_avoid = std::max(r.max_avoid, m.probe().avoid_drive);
  }
  return r;
}
}  // namespace

TEST(GraspMovement, BiasTriggersAGraspAfterCirclingAndALiftRewardsTheAssociation) {
  SmmModel m(defaults(), 2);
  Plant plant;
  const PlantRun r = run_plant(m, plant, 200);
  ASSERT_GT(r.first_grasp, 20) << "grasp came without circling first";
  EXPECT_LT(r.first_grasp, 80);
  ASSERT_GT(r.carry, r.first_grasp);
  EXPECT_GT(m.grasp_weights().maxCoeff(), 0.0f);  // v > 0 with Q and the trace: Eq. 4 grew
  EXPECT_EQ(m.avoid_weights().maxCoeff(), 0.0f);  // no failed lift
  EXPECT_EQ(r.max_fail, 0.0);
  ASSERT_GT(r.free_again, r.carry) << "the removed peg was not noticed";
  EXPECT_EQ(m.step(plant.observe(m)).gripper, 0.0);  // gripper open again, carrying on
}

// The default is the paper's single value system: a failed lift lets go and drives the robot on,
// but teaches nothing; with model.fail_value_gain > 0 it also teaches the avoid association.
TEST(GraspMovement, AFailedLiftLetsGoAndTeachesAvoidingOnlyWithAFailureValue) {
  for (double fail_value_gain : {0.0, 1.0}) {
    SmmParams p = defaults();
    ASSERT_EQ(p.fail_value_gain, 0.0);
    p.fail_value_gain = fail_value_gain;
    SmmModel m(p, 2);
    Plant plant;
    plant.liftable = false;
    const PlantRun r = run_plant(m, plant, 200);
    ASSERT_GT(r.first_grasp, 0);
    EXPECT_EQ(r.carry, -1);
    EXPECT_EQ(r.max_fail, 1.0);
    EXPECT_GT(r.max_avoid, 0.5);  // the robot moves on either way
    ASSERT_GT(r.free_again, r.first_grasp);
    EXPECT_EQ(m.grasp_weights().maxCoeff(), 0.0f);  // no lift, no value signal: nothing grows
    if (fail_value_gain > 0)
      EXPECT_GT(m.avoid_weights().maxCoeff(), 0.0f);
    else
      EXPECT_EQ(m.avoid_weights().maxCoeff(), 0.0f);
  }
}

// DEVIATION [S] 2.3 ("if not it moves on"): after a failed lift the avoid drive L inhibits turn
// towards object by (1 - L), so the robot leaves the peg instead of circling it again at once.
TEST(GraspMovement, AfterAFailedLiftTheAvoidDriveInhibitsTurnTowards) {
  for (double inhibition : {1.0, 0.0}) {
    SmmParams p = defaults();
    p.leave_turn_inhibition = inhibition;
    SmmModel m(p, 2);
    Plant plant;
    plant.liftable = false;
    run_plant(m, plant, 200, true);  // up to the end of the failed attempt
    ASSERT_EQ(m.phase(), GraspPhase::free);
    ASSERT_GT(m.probe().avoid_drive, 0.3);
    // the lateral sensor sees the peg (plant: ir[5] = 100 while free); the turn output is the
    // setpoint controller's times (1 - L)
    m.step(plant.observe(m));
    const double L = m.probe().avoid_drive;
    const double turn = m.outputs().turn.right - m.outputs().turn.left;
    Proximity x{};
    x[5] = 100 / 1023.0;
    const Wheels full = turn_towards_object(p, x, 0.0, 1.0);
    const double full_turn = full.right - full.left;
    ASSERT_NE(full_turn, 0.0);
    if (inhibition > 0)
      EXPECT_LT(std::fabs(turn), (1.0 - 0.9 * L) * std::fabs(full_turn)) << "L " << L;
    else
      EXPECT_NEAR(std::fabs(turn), std::fabs(full_turn), 0.05 * std::fabs(full_turn));
  }
}

TEST(GraspMovement, LearnedAssociationShortensTheCircling) {
  SmmModel naive(defaults(), 2);
  Plant p1;
  const PlantRun before = run_plant(naive, p1, 200, true);
  // the same map, with the grasp weights learned over several lifts
  SmmModel trained(defaults(), 2);
  for (int trial = 0; trial < 6; ++trial) {
    Plant p;
    ASSERT_GT(run_plant(trained, p, 200, true).carry, 0);
  }
  Plant p2;
  const PlantRun after = run_plant(trained, p2, 200, true);
  ASSERT_GT(before.first_grasp, 0);
  ASSERT_GT(after.first_grasp, 0);
  EXPECT_LT(after.first_grasp, before.first_grasp);
}

TEST(SmmModel, AssociationReadOutsAreActivityWeightedMeanWeightsTimesTheContact) {
  SmmModel m(defaults(), 2);
  m.set_learning(false);
  const int n = m.map().units();
  m.mutable_grasp_weights().setConstant(0.3f);  // a constant weight: any activity reads 0.3
  for (int j = 0; j < n; ++j) m.mutable_avoid_weights()[j] = j < n / 2 ? 1.0f : 0.0f;
  robot::Observation o{};
  m.step(o);  // nothing seen yet: no contact, both read-outs 0
  EXPECT_EQ(m.probe().grasp_assoc, 0.0);
  EXPECT_EQ(m.probe().avoid_assoc, 0.0);
  o.ir[0] = 300;  // left lateral sensor on: contact 1
  m.step(o);
  // put every unit near the input the map now sees, at different distances, so the activity is
  // well above the read-out's floor and differs between units
  for (int j = 0; j < n; ++j) {
    m.mutable_map().mutable_weights().col(j) = m.input();
    m.mutable_map().mutable_weights()(0, j) += 0.02f * static_cast<float>(j);
  }
  m.step(o);
  const Eigen::VectorXf& a = m.map().normalized();
  ASSERT_GT(a.sum(), 1e-3f);
  EXPECT_NEAR(m.probe().grasp_assoc, 0.3, 1e-6);
  EXPECT_NEAR(m.probe().avoid_assoc, a.head(n / 2).sum() / a.sum(), 1e-6);
  EXPECT_GT(m.probe().avoid_assoc, 0.5);  // the first half of the units is nearer the input
}

TEST(GraspMovement, FrozenLearningChangesNoWeights) {
  SmmModel m(defaults(), 2);
  m.set_learning(false);
  const Eigen::MatrixXf som = m.map().weights();
  Plant plant;
  run_plant(m, plant, 200);
  EXPECT_EQ((m.map().weights() - som).norm(), 0.0f);
  EXPECT_EQ(m.grasp_weights().norm(), 0.0f);
}

// ---------------------------------------------------------------- determinism

TEST(SmmModel, SameSeedAndObservationsGiveIdenticalCommands) {
  auto run = [](std::uint64_t seed) {
    SmmModel m(defaults(), seed);
    Rng rng(99);
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&h](double d) {
      std::uint64_t b;
      std::memcpy(&b, &d, sizeof b);
      h = (h ^ b) * 1099511628211ull;
    };
    for (int t = 0; t < 500; ++t) {
      robot::Observation o;
      for (auto& r : o.ir) r = rng.bernoulli(0.4) ? rng.uniform(0, 1023) : 0;
      o.arm = 128;
      o.weight = rng.bernoulli(0.05) ? 200 : 0;
      const robot::Command c = m.step(o);
      mix(c.wheel_speed[0]);
      mix(c.wheel_speed[1]);
      mix(c.arm);
      mix(c.gripper);
      mix(m.probe().q);
    }
    for (int i = 0; i < m.map().weights().size(); ++i) mix(m.map().weights().data()[i]);
    return h;
  };
  EXPECT_EQ(run(42), run(42));
  EXPECT_NE(run(42), run(43));  // the seed draws the initial map
}

// the frontal deadlock of the 50-trial run (trial 12, step 5500: peg front-left, wall ahead; both
// diagonal sensors on, forward drive cancelled, left / right turns cancelling): with the stall
// reaction the robot turns on the spot away from the more proximal (left) side; without, it stays
TEST(SmmModel, FrontalDeadlockBecomesAnEscapeTurn) {
  const robot::Observation a = obs_with_ir({0, 324, 144, 278, 147, 0});
  const robot::Observation b = obs_with_ir({0, 452, 119, 234, 165, 0});
  for (int stall : {0, 30}) {
    SmmParams p = defaults();
    p.turn_in_front_inhibition = 0;  // the deadlock as it was met (turning in not yet inhibited)
    p.stall_steps = stall;
    SmmModel m(p, 1);
    double most_right = 0;
    for (int k = 0; k < 120; ++k) {
      const robot::Command c = m.step(k % 2 ? b : a);
      most_right = std::max(most_right, c.wheel_speed[0] - c.wheel_speed[1]);
    }
    if (stall == 0) EXPECT_LT(most_right, 0.04);
    else EXPECT_GT(most_right, 0.05);
  }
}

// the same deadlock held for good (a corner): each escape that re-triggers soon after the last one
// lasts stall_escape_growth times longer, up to 8 x stall_escape_steps
TEST(SmmModel, RepeatedDeadlockGetsLongerEscapes) {
  const robot::Observation a = obs_with_ir({0, 324, 144, 278, 147, 0});
  const robot::Observation b = obs_with_ir({0, 452, 119, 234, 165, 0});
  for (double growth : {1.0, 2.0}) {
    SmmParams p = defaults();
    p.turn_in_front_inhibition = 0;  // the deadlock of the test above
    p.stall_escape_growth = growth;
    SmmModel m(p, 1);
    std::vector<int> escapes;  // lengths of the escape turns, in steps
    int run = 0;
    for (int k = 0; k < 900; ++k) {
      const robot::Command c = m.step(k % 2 ? b : a);
      if (c.wheel_speed[0] - c.wheel_speed[1] > 0.03) {  // escapes 0.04-0.08, else < 0.021
        ++run;
      } else if (run > 0) {
        escapes.push_back(run);
        run = 0;
      }
    }
    ASSERT_GE(escapes.size(), 5u);
    const int e = p.stall_escape_steps;
    if (growth == 1.0) {
      for (int len : escapes) EXPECT_EQ(len, e);
    } else {
      EXPECT_EQ(escapes[0], e);
      EXPECT_EQ(escapes[1], 2 * e);
      EXPECT_EQ(escapes[2], 4 * e);
      EXPECT_EQ(escapes[3], 8 * e);
      EXPECT_EQ(escapes[4], 8 * e);  // capped
    }
  }
}

// an arm that never reaches its target (held at the floor): the robot backs off for
// arm_stuck_backoff_steps, then moves as usual for 10x as long, then backs off again
TEST(SmmModel, ArmStuckBackOffIsCapped) {
  for (int cap : {0, 30}) {
    SmmParams p = defaults();
    p.arm_stuck_backoff_steps = cap;
    SmmModel m(p, 1);
    robot::Observation o = obs_with_ir({});
    o.arm = 255;  // the target is arm_up: the arm does not follow
    int backing = 0, first_free = -1;
    const int steps = 600;
    for (int k = 0; k < steps; ++k) {
      const robot::Command c = m.step(o);
      const bool back = c.wheel_speed[0] < 0 && c.wheel_speed[1] < 0;
      backing += back;
      if (backing > 0 && !back && first_free < 0) first_free = k;
    }
    if (cap == 0) {
      EXPECT_EQ(backing, steps - p.release_steps);
      EXPECT_EQ(first_free, -1);
    } else {
      EXPECT_EQ(first_free, p.release_steps + cap + 1);
      EXPECT_LT(backing, steps / 5);
      EXPECT_GT(backing, cap);  // and it backs off again after the pause
    }
  }
}
