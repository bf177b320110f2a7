// src/models/smm/smm_params.h: the parameters of the [S] model (Extended Braitenberg
// Architecture + Sensory-Motor Map). One plain struct, bound field by field to a ParamTable
// (key "model.*", default, unit, range, reason). Defaults live only in smm_params.cpp.
//
// Units: speeds in m/s, times in s, IR / ambient as fractions of the raw 0..1023 scale,
// arm / gripper / barrier / weight in raw 0..255 (the sensor boundary), rates per control step
// where marked "1/step".
#pragma once
#include "core/params.h"

#include <string>

namespace categorize::smm {

struct SmmParams {
  // timing
  double control_period = 0;  // s, one step() call

  // move forward
  double forward_speed = 0;  // m/s

  // avoid obstacle (reflex part)
  double avoid_gain = 0;             // m/s per unit proximity difference
  double avoid_brake = 0;            // m/s per unit frontal proximity
  double avoid_head_on_gain = 0;     // m/s per unit frontal proximity (turn when head on)
  double avoid_lateral_weight = 0;   // 1, weight of sensors 0 / 5
  double avoid_diagonal_weight = 0;  // 1, weight of sensors 1 / 4
  double avoid_tie_bias = 0;         // 1, preferred turn when head on (+ = left)
  double avoid_tie_width = 0;        // 1, proximity difference that decides the head-on turn
  int stall_steps = 0;               // steps of no commanded motion before the escape turn (0 = off)
  double stall_speed = 0;            // m/s, |low-passed forward| and |low-passed omega| below this = stalled
  double stall_front = 0;            // fraction of 1023, low-passed front proximity needed to count as stalled
  int stall_escape_steps = 0;        // steps of the escape turn
  double stall_escape_growth = 1;    // escape re-triggered soon after the last one lasts this x longer (1 = off)
  int arm_stuck_backoff_steps = 0;   // steps: cap of the arm-stuck back-off (0 = unlimited)
  double stall_turn = 0;             // m/s per wheel, escape turn on the spot
  double stall_tau = 1;              // s, low-pass of the stall detector

  // turn towards object
  double turn_gain = 0;             // m/s per unit setpoint error
  double turn_setpoint = 0;         // fraction of 1023 the lateral sensor is held at
  double turn_on_threshold = 0;     // fraction of 1023: lateral sensor "on"
  double turn_on_width = 0;         // fraction of 1023: softness of "on"
  double turn_memory = 0;           // 1/step retention of the contact trace
  double turn_slowdown = 0;         // m/s taken off both wheels while in contact
  double turn_diagonal_weight = 0;     // 1: the held side reading is max(x_lateral, this * x_diagonal)
  double turn_in_front_inhibition = 0;  // 1: turning in is scaled by max(0, 1 - this x front sensor of that side)
  bool smm_gate_persistent_turn = true;  // SOM learning and trace gated by contact x persistent turn
  double leave_turn_inhibition = 0;  // 1: turn towards object is scaled by (1 - this * L)
  double turn_reference = 0;        // m/s: turn output that counts as activity 1 (bias to Q)
  double turn_persistence_tau = 0;  // s: low-pass of the turn output before it feeds Q

  // grasp: internal quantity Q
  double q_threshold = 0;         // 1
  double q_width = 0;             // 1, softness of the threshold
  double q_tau = 0;               // s, leak time constant of Q
  double bias_rate = 0;           // 1/s per unit turn-towards activity (designer's bias)
  double smm_q_gain = 0;          // 1/s per unit of sum_j w_j a_j
  double leave_q_inhibition = 0;  // 1/s per unit of the avoid drive L
  double grasp_brake = 0;         // 1, fraction of locomotion inhibited at g = 1 before the program runs

  // grasp: motor program (sensor-driven reflex chain)
  double arm_up = 0;             // raw 0..255, travel / carry position
  double arm_down = 0;           // raw 0..255, lowered in front
  double arm_tolerance = 0;      // raw
  double gripper_closed = 0;     // raw 0..255
  double barrier_threshold = 0;  // raw 0..255
  double orient_speed = 0;       // m/s per rad of object bearing
  double centre_min = 0;         // fraction of 1023: both front sensors see the object
  double approach_min = 0;       // fraction of 1023: farther than this the robot edges closer before lowering
  double approach_max = 0;       // fraction of 1023: closer than this the robot backs off before lowering
  double centre_tolerance = 0;   // 1: |x2 - x3| / (x2 + x3) counted as centred
  double creep_speed = 0;        // m/s
  int orient_max_steps = 0;      // steps
  int lower_max_steps = 0;       // steps
  int creep_max_steps = 0;       // steps
  int close_steps = 0;           // steps
  int lift_steps = 0;            // steps
  int release_steps = 0;         // steps

  // value systems
  double weight_threshold = 0;  // raw 0..255
  double weight_width = 0;      // raw
  double fail_value_gain = 0;   // value of a failed lift for the avoid association (0: the paper's single value system)
  double value_memory = 0;      // 1/step retention of both value signals

  // avoid drive L (learned part of avoid obstacle)
  double leave_tau = 0;           // s
  double leave_fail_drive = 0;    // 1/s while a lift fails
  double smm_leave_gain = 0;      // 1/s per unit of sum_j u_j a_j
  double assoc_competition = 0;   // 1: how much each association subtracts from the other
  double leave_turn_gain = 0;     // m/s per unit L
  double leave_forward_gain = 0;  // m/s per unit L

  // bring to nest
  double nest_gain = 0;           // m/s per unit light difference
  double nest_base_activity = 0;  // 1, activity with nothing lifted
  double nest_release_light = 0;  // fraction of 1023: the nest is reached

  // Sensory-Motor Map
  int smm_rows = 0;
  int smm_cols = 0;
  int smm_history = 0;          // length of the angular velocity vector
  double smm_beta = 0;          // [S] Eq. 3 leak
  double smm_ir_scale = 0;      // raw IR per input unit
  double smm_omega_scale = 0;   // m/s per input unit
  bool smm_omega_average = false;  // one input: the mean of the angular velocity vector
  double som_rate = 0;          // 1/step, initial Kohonen rate
  double som_rate_final = 0;    // 1/step
  double som_radius = 0;        // grid units, initial neighbourhood sd
  double som_radius_final = 0;  // grid units
  double som_decay_steps = 0;   // learning steps, time constant of the schedules
  double trace_rate = 0;        // 1/step, how fast the circling trace follows the map
  bool circling_trace = true;   // Eq. 4 uses the circling trace (true) or the current a_j (false)

  // [S] Eq. 4
  double eta = 0;      // 1/step
  double epsilon = 0;  // 1/step
};

const ParamTable<SmmParams>& smm_param_table();

// All problems of p (cross-field checks the table cannot express), joined by "; ", or "".
std::string validate(const SmmParams& p);

}  // namespace categorize::smm
