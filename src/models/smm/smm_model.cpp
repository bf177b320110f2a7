// src/models/smm/smm_model.cpp: one control step of the [S] model (see smm_model.h).
#include "models/smm/smm_model.h"

#include <algorithm>
#include <cmath>

namespace categorize::smm {

namespace {

constexpr std::uint64_t kMapInitStream = 0x534d4d;  // "SMM"

// SMM input: 8 IR values and the angular velocity vector, or its mean (model.smm_omega_average)
int omega_inputs(const SmmParams& p) { return p.smm_omega_average ? 1 : p.smm_history; }

SomParams som_params(const SmmParams& p) {
  SomParams s;
  s.rows = p.smm_rows;
  s.cols = p.smm_cols;
  s.dim = robot::kIrCount + omega_inputs(p);
  s.beta = static_cast<float>(p.smm_beta);
  s.rate = static_cast<float>(p.som_rate);
  s.rate_final = static_cast<float>(p.som_rate_final);
  s.radius = static_cast<float>(p.som_radius);
  s.radius_final = static_cast<float>(p.som_radius_final);
  s.decay_steps = static_cast<float>(p.som_decay_steps);
  return s;
}

// initial SOM weights: uniform over the plausible range of each input (IR 0..1023, omega within
// +-2 forward speeds), in input units
Eigen::VectorXf init_low(const SmmParams& p) {
  Eigen::VectorXf lo(robot::kIrCount + omega_inputs(p));
  lo.head(robot::kIrCount).setZero();
  lo.tail(omega_inputs(p)).setConstant(static_cast<float>(-2.0 * p.forward_speed / p.smm_omega_scale));
  return lo;
}
Eigen::VectorXf init_high(const SmmParams& p) {
  Eigen::VectorXf hi(robot::kIrCount + omega_inputs(p));
  hi.head(robot::kIrCount).setConstant(static_cast<float>(1023.0 / p.smm_ir_scale));
  hi.tail(omega_inputs(p)).setConstant(static_cast<float>(2.0 * p.forward_speed / p.smm_omega_scale));
  return hi;
}

Rng make_rng(std::uint64_t seed) { return Rng(stream_seed(seed, kMapInitStream)); }

}  // namespace

SmmModel::SmmModel(const SmmParams& p, std::uint64_t seed)
    : p_(p),
      map_([&] {
        Rng rng = make_rng(seed);
        return SensoryMotorMap(som_params(p), init_low(p), init_high(p), rng);
      }()),
      input_(Eigen::VectorXf::Zero(robot::kIrCount + omega_inputs(p))),
      omega_(Eigen::VectorXf::Zero(p.smm_history)),
      trace_(Eigen::VectorXf::Zero(p.smm_rows * p.smm_cols)),
      w_grasp_(Eigen::VectorXf::Zero(p.smm_rows * p.smm_cols)),
      w_avoid_(Eigen::VectorXf::Zero(p.smm_rows * p.smm_cols)),
      arm_target_(p.arm_up) {
  probe_.units = map_.units();
  probe_.activation = map_.activation().data();
  probe_.normalized = map_.normalized().data();
}

robot::Command SmmModel::step(const robot::Observation& obs) {
  const double dt = p_.control_period;
  Proximity x;
  Light light;
  for (int i = 0; i < robot::kIrCount; ++i) x[i] = std::clamp(obs.ir[i] / 1023.0, 0.0, 1.0);
  for (int i = 0; i < robot::kAmbientCount; ++i) light[i] = std::clamp(obs.ambient[i] / 1023.0, 0.0, 1.0);

  // value system: the weight sensor ("reinforcement whenever the weight sensor is on"), with a
  // short memory so that a lift the harness ends after one sensed step counts for a few steps
  value_ = std::max(ramp(obs.weight, p_.weight_threshold, p_.weight_width), p_.value_memory * value_);
  const double value = value_;
  const double weight_now = ramp(obs.weight, p_.weight_threshold, p_.weight_width);

  // turn towards object: which lateral sensor is (or just was) on
  update_contact(p_, x, contact_left_, contact_right_);
  const double contact = std::max(contact_left_, contact_right_);

  // SMM input: the 8 IR readings and the angular velocity vector (scaled: DEVIATION, see docs)
  for (int i = 0; i < robot::kIrCount; ++i) input_[i] = static_cast<float>(obs.ir[i] / p_.smm_ir_scale);
  if (p_.smm_omega_average)  // DEVIATION [S] 10-dim omega: its mean (model.smm_omega_average, see docs)
    input_[robot::kIrCount] = static_cast<float>(omega_.mean() / p_.smm_omega_scale);
  else
    for (int k = 0; k < p_.smm_history; ++k)
      input_[robot::kIrCount + k] = static_cast<float>(omega_[k] / p_.smm_omega_scale);
  const int winner = map_.activate(input_);  // [S] Eq. 3
  const Eigen::VectorXf& a = map_.normalized();

  // the map organizes on, and the trace holds, what the robot senses while it circles
  const bool moving_freely = phase_ == GraspPhase::free;
  // DEVIATION (model.smm_gate_persistent_turn): the gate is also weighted by the persistent turn of
  // turn towards object (the activity that feeds Q, from the last step), so that the map and the
  // trace follow circling a peg, not moving along walls (whose corrections cancel) or the bumps of
  // an approach
  const double persistent = std::min(1.0, std::fabs(turn_persistence_) / p_.turn_reference);
  const float circling_gate =
      moving_freely ? static_cast<float>(contact * (p_.smm_gate_persistent_turn ? persistent : 1.0)) : 0.0f;
  if (learning_) map_.learn(input_, winner, circling_gate);
  const float follow = static_cast<float>(p_.trace_rate) * circling_gate;
  for (int j = 0; j < trace_.size(); ++j) trace_[j] += follow * (a[j] - trace_[j]);

  // learned inputs of the grasp quantity and of the avoid drive: sum_j w_j a_j, taken relative to the
  // total map activity (DEVIATION, see docs: keeps the drive independent of how many units respond)
  // and passed through the contact of turn towards object (the associations are about objects)
  // The two associations compete: what the map associates with leaving inhibits Q, what it
  // associates with grasping inhibits leaving (a map that cannot tell the pegs apart then falls
  // back to the designer's bias instead of shutting one behaviour off)
  const double total_activity = std::max(1e-6f, a.sum());
  const double grasp_assoc = contact * w_grasp_.dot(a) / total_activity;
  const double avoid_assoc = contact * w_avoid_.dot(a) / total_activity;
  const double smm_to_q = grasp_assoc - p_.assoc_competition * avoid_assoc;
  const double smm_to_avoid = std::max(0.0, avoid_assoc - p_.assoc_competition * grasp_assoc);

  // processes writing onto the speed quantities
  lifted_ = phase_ == GraspPhase::carry ? weight_now : 0.0;
  outputs_.forward = move_forward(p_);
  outputs_.avoid = avoid_obstacle(p_, x);
  // DEVIATION [S] 2.2 (model.stall_steps): no-progress reaction of avoid obstacle, from the model's own
  // commands and the front sensors: a frontal deadlock (forward drive cancelled, left / right turns
  // cancelling, something ahead) becomes a short committed turn on the spot, away from the side with
  // more proximity (paper silent; docs/model-smm.md, "Step-cap traps (05:05 UTC)")
  if (p_.stall_steps > 0) {
    const double side = (p_.avoid_lateral_weight * x[5] + p_.avoid_diagonal_weight * x[4] + x[3]) -
                        (p_.avoid_lateral_weight * x[0] + p_.avoid_diagonal_weight * x[1] + x[2]);
    const double k = std::min(1.0, dt / p_.stall_tau);
    stall_side_ += k * (side - stall_side_);
    stall_front_ += k * (std::max(x[2], x[3]) - stall_front_);
    if (escape_left_ > 0) {
      --escape_left_;
      since_escape_ = 0;
      outputs_.avoid += turn_left(escape_dir_ * p_.stall_turn);
    } else if (moving_freely && stall_front_ > p_.stall_front && std::fabs(stall_forward_) < p_.stall_speed &&
               std::fabs(stall_omega_) < p_.stall_speed) {
      if (++stall_count_ >= p_.stall_steps) {
        stall_count_ = 0;
        // DEVIATION [S] 2.2 (model.stall_escape_growth): a deadlock that comes back right after an
        // escape (a corner) gets a longer escape turn each time (capped at 8x)
        const bool again = since_escape_ <= 2 * p_.stall_steps;
        escape_length_ = again ? std::min(8 * p_.stall_escape_steps,
                                          static_cast<int>(std::lround(p_.stall_escape_growth * escape_length_)))
                               : p_.stall_escape_steps;
        escape_left_ = escape_length_;
        escape_dir_ = stall_side_ >= 0 ? 1.0 : -1.0;  // more on the right -> turn left
      }
    } else {
      stall_count_ = 0;
    }
    if (escape_left_ == 0 && since_escape_ < (1 << 20)) ++since_escape_;
  }
  outputs_.leave = leave_object(p_, avoid_drive_, contact_left_, contact_right_);
  outputs_.turn = turn_towards_object(p_, x, contact_left_, contact_right_);
  {  // DEVIATION [S] 2.3: the avoid drive (moving on) inhibits turn towards object
    const double keep = std::max(0.0, 1.0 - p_.leave_turn_inhibition * avoid_drive_);
    outputs_.turn.left *= keep;
    outputs_.turn.right *= keep;
  }
  outputs_.nest = bring_to_nest(p_, light, p_.nest_base_activity + (1.0 - p_.nest_base_activity) * lifted_);

  // grasp quantity Q: the turn-towards activity adds to it (designer's bias), the SMM through w_j,
  // the avoid drive drains it; held while the grasp movement runs
  // turn-towards activity = its persistent (low-passed, signed) turn: circling an object turns one
  // way for seconds; moving along a wall needs corrections of both signs that cancel
  const double turn_now = 0.5 * (outputs_.turn.right - outputs_.turn.left);
  turn_persistence_ += (dt / p_.turn_persistence_tau) * (turn_now - turn_persistence_);
  const double turn_activity = std::min(1.0, std::fabs(turn_persistence_) / p_.turn_reference);
  if (moving_freely) {
    q_ += dt * (p_.bias_rate * turn_activity + p_.smm_q_gain * smm_to_q - p_.leave_q_inhibition * avoid_drive_ -
                q_ / p_.q_tau);
    q_ = std::max(0.0, q_);
  }

  grasp_program(obs, x, weight_now);

  // avoid drive L: a failed lift and the SMM push it up (saturating at 1), it leaks
  const double after_failure = phase_ == GraspPhase::release && failed_ ? 1.0 : 0.0;
  const double drive =
      p_.leave_fail_drive * std::max({after_failure, fail_value_, missed_}) + p_.smm_leave_gain * smm_to_avoid;
  avoid_drive_ += dt * (std::max(0.0, drive) * (1.0 - avoid_drive_) - avoid_drive_ / p_.leave_tau);
  avoid_drive_ = std::clamp(avoid_drive_, 0.0, 1.0);

  // [S] Eq. 4 for both associations, gated by their value signals; the avoid one learns only with
  // model.fail_value_gain > 0 (DEVIATION, off by default: the paper's single value system)
  if (learning_) {
    const Eigen::VectorXf& pre = p_.circling_trace ? trace_ : a;
    const auto eta = static_cast<float>(p_.eta), eps = static_cast<float>(p_.epsilon);
    association_update(static_cast<float>(value), static_cast<float>(q_ / p_.q_threshold), pre, w_grasp_, eta, eps);
    association_update(static_cast<float>(p_.fail_value_gain * fail_value_), static_cast<float>(avoid_drive_), pre,
                       w_avoid_, eta, eps);
  }

  // [S] Eq. 1: superposition; [S] Eq. 2: angular velocity from the speed quantities
  const Wheels s = outputs_.sum();
  for (int k = p_.smm_history - 1; k > 0; --k) omega_[k] = omega_[k - 1];
  omega_[0] = static_cast<float>(s.left - s.right);
  {
    const double k = std::min(1.0, dt / p_.stall_tau);
    stall_forward_ += k * (0.5 * (s.left + s.right) - stall_forward_);
    stall_omega_ += k * ((s.left - s.right) - stall_omega_);
  }

  robot::Command cmd;
  cmd.wheel_speed = {s.left, s.right};
  cmd.arm = arm_target_;
  cmd.gripper = gripper_target_;

  probe_.q = q_;
  probe_.value = value;
  probe_.winner = winner;
  probe_.grasping = phase_ == GraspPhase::lower || phase_ == GraspPhase::creep || phase_ == GraspPhase::close ||
                    phase_ == GraspPhase::lift;
  probe_.circling = moving_freely && contact > 0.5;
  probe_.direction = contact > 0.5 ? (contact_left_ >= contact_right_ ? 1 : -1) : 0;
  probe_.avoid_drive = avoid_drive_;
  probe_.fail_value = fail_value_;
  probe_.grasp_drive = logistic((q_ - p_.q_threshold) / p_.q_width);
  probe_.grasp_assoc = grasp_assoc;
  probe_.avoid_assoc = avoid_assoc;
  probe_.phase = static_cast<int>(phase_);
  probe_.contact = contact;
  probe_.map_gate = circling_gate;
  return cmd;
}

// The grasp movement: a reflex chain driven by the arm, gripper, barrier and weight sensors.
// While it runs the grasp process inhibits locomotion by writing -(sum of the other outputs)
// onto the speed quantities (so Eq. 1 stays a plain sum) and adds its own small movements.
void SmmModel::grasp_program(const robot::Observation& obs, const Proximity& x, double value) {
  Wheels others = outputs_.forward;
  others += outputs_.avoid;
  others += outputs_.leave;
  others += outputs_.turn;
  others += outputs_.nest;

  const double g = logistic((q_ - p_.q_threshold) / p_.q_width);
  double strength = 0;
  const double bearing = object_bearing(x, strength);
  const bool holding = obs.barrier >= p_.barrier_threshold;
  constexpr double kSeen = 0.05;  // sum of front x: something is there to orient to

  Wheels own;
  double inhibit = 1.0;
  fail_value_ *= p_.value_memory;  // the failed-lift value system has the same memory as v
  missed_ = 0;
  ++phase_steps_;
  auto end_attempt = [&](bool failed) {  // Q is held through the release, reset when it ends
    failed_ = failed;
    if (failed) fail_value_ = 1.0;  // F: a peg was in the fingers but the weight stayed low
    begin(GraspPhase::release);
  };

  switch (phase_) {
    case GraspPhase::free: {
      inhibit = p_.grasp_brake * g;  // the robot slows as Q nears its threshold
      arm_target_ = p_.arm_up;
      gripper_target_ = 0;
      // the arm does not follow (caught on something): back off until it does
      if (std::fabs(obs.arm - arm_target_) > 3 * p_.arm_tolerance) {
        ++arm_stuck_steps_;
        if (arm_stuck_steps_ > p_.release_steps) {
          inhibit = 1;
          own = {-p_.creep_speed, -p_.creep_speed};
          // DEVIATION (model.arm_stuck_backoff_steps): back off at most this long, then move as usual
          // for 10x as long before backing off again (an arm held at the floor for good otherwise
          // backs the robot into a corner until the step cap)
          if (p_.arm_stuck_backoff_steps > 0 && arm_stuck_steps_ > p_.release_steps + p_.arm_stuck_backoff_steps)
            arm_stuck_steps_ = -10 * p_.arm_stuck_backoff_steps;
        }
      } else {
        arm_stuck_steps_ = 0;
      }
      const bool something_there = std::max(contact_left_, contact_right_) > 0.5 || strength > kSeen;
      if (g >= 0.5 && something_there) {
        side_ = contact_left_ >= contact_right_ ? 1 : -1;
        barrier_seen_ = false;
        begin(GraspPhase::orient);
      }
      break;
    }
    case GraspPhase::orient: {  // bring the object in front of the gripper, centred between sensors 2 and 3
      double front = 0;
      const double balance = front_balance(x, front);
      const bool ahead = x[2] > p_.centre_min && x[3] > p_.centre_min;
      if (front > 2 * p_.centre_min)
        own = turn_left(p_.orient_speed * balance);
      else
        own = turn_left(p_.orient_speed * (strength > kSeen ? bearing : side_ * 1.5708));
      // hold the object in the approach window: the lowered gripper's barrier crosses ~22 mm ahead
      // of the body, so a near surface at ~10-20 mm puts a 1.5 or 3 cm peg across it
      const double nearest = std::max(x[2], x[3]);
      const bool too_close = nearest > p_.approach_max;
      const bool too_far = nearest < p_.approach_min;
      if (too_close) own += Wheels{-p_.creep_speed, -p_.creep_speed};
      if (ahead && too_far) own += Wheels{p_.creep_speed, p_.creep_speed};
      if (ahead && !too_close && !too_far && std::fabs(balance) < p_.centre_tolerance)
        begin(GraspPhase::lower);
      else if (phase_steps_ >= p_.orient_max_steps)
        end_attempt(false);
      break;
    }
    case GraspPhase::lower: {
      arm_target_ = p_.arm_down;
      gripper_target_ = 0;
      if (std::fabs(obs.arm - p_.arm_down) <= p_.arm_tolerance || phase_steps_ >= p_.lower_max_steps)
        begin(GraspPhase::creep);
      break;
    }
    case GraspPhase::creep: {  // until the peg is between the fingers, keeping it centred and in the window
      const double nearest = std::max(x[2], x[3]);
      const double dir = nearest > p_.approach_max ? -1.0 : 1.0;
      own = {dir * p_.creep_speed, dir * p_.creep_speed};
      double front = 0;
      const double balance = front_balance(x, front);
      if (front > 2 * p_.centre_min) own += turn_left(p_.orient_speed * balance);
      if (holding || phase_steps_ >= p_.creep_max_steps) begin(GraspPhase::close);
      break;
    }
    case GraspPhase::close: {
      gripper_target_ = p_.gripper_closed;
      if (phase_steps_ >= p_.close_steps) {
        barrier_seen_ = holding;
        begin(GraspPhase::lift);
      }
      break;
    }
    case GraspPhase::lift: {
      arm_target_ = p_.arm_up;
      gripper_target_ = p_.gripper_closed;
      if (value >= 0.5)
        begin(GraspPhase::carry);
      else if (phase_steps_ >= p_.lift_steps)
        end_attempt(barrier_seen_ && holding);  // in the fingers but not lifted: too heavy
      break;
    }
    case GraspPhase::carry: {  // bring to nest does the steering
      inhibit = 0;
      arm_target_ = p_.arm_up;
      gripper_target_ = p_.gripper_closed;
      const double front_light = *std::max_element(obs.ambient.begin(), obs.ambient.begin() + 6) / 1023.0;
      if (!holding && value < 0.5) {  // the peg is gone: open and carry on
        end_attempt(false);
        delivered_ = true;
      } else if (front_light >= p_.nest_release_light)
        begin(GraspPhase::deposit);
      break;
    }
    case GraspPhase::deposit: {
      arm_target_ = p_.arm_down;
      gripper_target_ = p_.gripper_closed;
      if (std::fabs(obs.arm - p_.arm_down) <= p_.arm_tolerance || phase_steps_ >= p_.lower_max_steps) {
        end_attempt(false);
        delivered_ = true;
      }
      break;
    }
    case GraspPhase::release: {  // open, lift, back away from the object
      gripper_target_ = 0;
      own = {-p_.creep_speed, -p_.creep_speed};
      if (obs.gripper < 0.25 * p_.gripper_closed || 2 * phase_steps_ >= p_.release_steps) arm_target_ = p_.arm_up;
      missed_ = failed_ || delivered_ ? 0.0 : 1.0;  // a miss also turns the robot away (no value)
      if (phase_steps_ >= p_.release_steps) {
        q_ = 0;
        failed_ = false;
        delivered_ = false;
        begin(GraspPhase::free);
      }
      break;
    }
  }
  outputs_.grasp = {-inhibit * others.left + own.left, -inhibit * others.right + own.right};
}

}  // namespace categorize::smm
