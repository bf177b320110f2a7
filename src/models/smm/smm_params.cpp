// src/models/smm/smm_params.cpp: the [S] parameter table (defaults and the reason for each).
#include "models/smm/smm_params.h"

#include <fmt/format.h>

namespace categorize::smm {

namespace {

ParamTable<SmmParams> build() {
  using P = SmmParams;
  ParamTable<P> t;
  t.real("model.control_period", &P::control_period, 0.1, Bounds::above(0), "s",
         "one control step; the project's harness calls step() every 0.1 s (the paper counts 'steps')");

  // move forward
  t.real("model.forward_speed", &P::forward_speed, 0.03, Bounds::closed(0, 0.5), "m/s",
         "default speed of move forward (paper silent; the arena's 1 m is crossed in 33 s). 0.03 (was "
         "0.04), with turn_slowdown 0.02 and the leave gains: fewer pegs lost while circling, large / "
         "small grasped before learning 10.8 / 16.0 -> 17.8 / 18.0 of 20 (harness, 6 trials)");

  // avoid obstacle
  t.real("model.avoid_gain", &P::avoid_gain, 0.06, Bounds::at_least(0), "m/s",
         "turn away from the side with more proximity: at a full-scale difference the wheels differ "
         "by 2x this, enough to turn on the spot at forward_speed");
  t.real("model.avoid_brake", &P::avoid_brake, 0.04, Bounds::at_least(0), "m/s",
         "both wheels slow down with frontal proximity; a full-scale head-on reading stops (and "
         "slightly reverses) the forward drive. 0.03 (= forward_speed) measured worse: large pegs "
         "grasped before learning 17.8 -> 14.7 of 20 (harness, 6 trials)");
  t.real("model.avoid_head_on_gain", &P::avoid_head_on_gain, 0.04, Bounds::at_least(0), "m/s",
         "turn when an obstacle is straight ahead (left/right balanced): 'it will first turn'");
  t.real("model.avoid_lateral_weight", &P::avoid_lateral_weight, 0.3, Bounds::closed(0, 1), "1",
         "lateral sensors 0/5 push away weakly, so that with turn towards object the robot keeps a "
         "distance while moving along (the coordination the paper describes)");
  t.real("model.avoid_diagonal_weight", &P::avoid_diagonal_weight, 0.7, Bounds::closed(0, 1), "1",
         "diagonal sensors 1/4 push away more strongly than the lateral ones; front 2/3 weigh 1");
  t.real("model.avoid_tie_bias", &P::avoid_tie_bias, 1.0, Bounds::closed(-1, 1), "1",
         "head-on with a balanced reading the robot turns left (+); an imbalance larger than "
         "avoid_tie_width decides instead. 1 (was 0.2): with 0.2 the IR noise in a corner flipped the "
         "turn every step and the robot stayed wedged for 40,000 steps (measured)");
  t.real("model.avoid_tie_width", &P::avoid_tie_width, 0.05, Bounds::above(0), "1",
         "proximity difference (fraction of 1023) over which the head-on turn direction changes "
         "smoothly (tanh)");

  // turn towards object
  t.integer("model.stall_steps", &P::stall_steps, 30, Bounds::at_least(0), "steps",
             "DEVIATION [S] (paper silent): when the model's own wheel command, low-passed over stall_tau, has had "
             "neither forward speed nor turn (both below stall_speed) for this many steps while moving freely, "
             "avoid obstacle turns on the spot (stall_turn) for stall_escape_steps, away from the side with more "
             "proximity. Removes the frontal deadlock of the 50-trial run (wall / peg+wall / two pegs seen by "
             "both diagonal sensors: forward_speed - turn_slowdown - avoid_brake x ~ 0 and the left/right turns "
             "cancel, noise flipping the head-on tie-break); 0 = off");
  t.real("model.stall_speed", &P::stall_speed, 0.006, Bounds::above(0), "m/s",
         "stall detector threshold on the size of the low-passed mean wheel command and of the low-passed "
         "omega; circling a peg runs at ~0.01 m/s forward, a frontal deadlock below 0.002 (0.004 missed a "
         "corner where the command kept -0.005 m/s: step-cap trap with turn_in_front_inhibition)");
  t.real("model.stall_front", &P::stall_front, 0.1, Bounds::closed(0, 1), "fraction of 1023",
         "the stall counts only with something ahead (stall_tau low-passed max of the front sensors 2, 3 above this; "
         "0.15-0.3 in the deadlocks): a robot stopped beside a single peg (lateral contact only, "
         "SmmWorldCircling) keeps it");
  t.integer("model.stall_escape_steps", &P::stall_escape_steps, 8, Bounds::at_least(1), "steps",
             "duration of the escape turn: 8 x 0.1 s at stall_turn ~ 0.9 rad, enough to take the obstacle off "
             "the front sensors and keep a peg on the lateral one (30 steps, ~3.4 rad, made the robot leave a "
             "single peg it had stopped beside: SmmWorldCircling failed)");
  t.real("model.stall_escape_growth", &P::stall_escape_growth, 2.0, Bounds::closed(1, 4), "1",
         "DEVIATION [S] 2.2 (paper silent): an escape that re-triggers within 2 x stall_steps of the last "
         "one's end lasts this times longer (capped at 8 x stall_escape_steps): in a corner 0.9 rad brings "
         "the robot back into the same deadlock (step-cap traps with turn_in_front_inhibition); 1 = off");
  t.integer("model.arm_stuck_backoff_steps", &P::arm_stuck_backoff_steps, 30, Bounds::at_least(0), "steps",
             "DEVIATION (paper silent): the back-off when the arm does not follow its target lasts at most "
             "this long (3 s), then the robot moves as usual for 10x as long before backing off again; 0 = "
             "unlimited (an arm held at 255 for good backed the robot into a corner until the step cap)");
  t.real("model.stall_turn", &P::stall_turn, 0.03, Bounds::at_least(0), "m/s",
         "escape turn per wheel (= forward_speed): ~1.1 rad/s on the spot");
  t.real("model.stall_tau", &P::stall_tau, 1.0, Bounds::above(0), "s",
         "time constant of the stall detector's low-passes (own wheel command, side and front proximity): "
         "longer than the ~0.3 s left / right flips of the deadlock's noisy tie-break, shorter than the 3 s "
         "(stall_steps) it must last");
  t.real("model.turn_gain", &P::turn_gain, 0.12, Bounds::at_least(0), "m/s",
         "turn towards the side of a lateral contact in proportion to (setpoint - reading); at a lost "
         "contact this turns with about 0.036 m/s per wheel, the curvature of circling a 1.5-3 cm peg");
  t.real("model.turn_setpoint", &P::turn_setpoint, 0.3, Bounds::open(0, 1), "fraction of 1023",
         "the lateral reading the process tries to maintain ('tries to maintain this condition')");
  t.real("model.turn_on_threshold", &P::turn_on_threshold, 0.04, Bounds::open(0, 1), "fraction of 1023",
         "a lateral sensor counts as 'on' above about 40 raw (above the noise floor)");
  t.real("model.turn_on_width", &P::turn_on_width, 0.01, Bounds::above(0), "fraction of 1023",
         "half width of the soft 'on' ramp (smoothstep, exactly 0 below threshold - width)");
  t.real("model.turn_memory", &P::turn_memory, 0.92, Bounds::closed(0, 1), "1/step",
         "retention of the contact trace: ~1.2 s, so the robot keeps turning towards a contact it just "
         "lost (that is what makes it circle a peg instead of passing it)");
  t.real("model.turn_slowdown", &P::turn_slowdown, 0.02, Bounds::at_least(0), "m/s",
         "turn towards object slows both wheels by this times the contact trace: 0.03 -> 0.01 m/s "
         "while moving along, so the robot stays with the peg it circles (0.02, was 0.01, see "
         "forward_speed; with forward_speed 0.03, 0.01 / 0.015 gave 13.8 / 13.0 large grasped before "
         "learning of 20, 0.02 gives 17.8; cost: a lone peg, grasping off, is circled < 1 round in 40 s "
         "and the robot may stop beside it; the earlier 0.01 was chosen so the narrow-cone lateral sensor keeps a 1.5 cm peg through the turn "
         "(single-peg probe: lateral contact 400/400 steps for both sizes, was 120-260/400 for the "
         "small peg, which was lost after ~20 s)");
  t.real("model.turn_diagonal_weight", &P::turn_diagonal_weight, 0.0, Bounds::closed(0, 1), "1",
         "the reading held at the setpoint is max(x_lateral, this x_diagonal); 0 = the lateral sensor "
         "alone");
  t.real("model.turn_in_front_inhibition", &P::turn_in_front_inhibition, 6.0, Bounds::closed(0, 20),
         "1 per fraction of 1023",
         "DEVIATION [S] 2.3 (paper silent): turning in towards a contact (held reading below the setpoint) "
         "is scaled by max(0, 1 - this x that side's front sensor): with the peg already ahead, turn towards "
         "object stops pulling the robot into it and avoid obstacle turns it away until the peg is beside "
         "it. 0 (off): before a grasp the robot is parked facing the peg (peg on a front sensor in 64/53 % "
         "of the pre-grasp steps, large/small; nearly still 42/30 %), 6: 2/1 % and 0/1 %, peg on the "
         "lateral or diagonal sensor 81/83 % (probe, 4 trials); 50 trials: same 4 of 7 claims, 0 trials "
         "at the step cap, 9 % fewer steps");
  t.real("model.turn_reference", &P::turn_reference, 0.01, Bounds::above(0), "m/s",
         "persistent turn output counted as turn-towards activity 1 for the bias to Q; circling a peg "
         "at 0.03 m/s needs ~0.012-0.018 m/s per wheel for seconds (0.02 left steady circling at "
         "activity ~0.7, so Q saturated just below threshold)");
  t.real("model.turn_persistence_tau", &P::turn_persistence_tau, 1.0, Bounds::above(0), "s",
         "the activity that feeds Q is the turn output low-passed with this time constant (signed): "
         "circling turns one way for seconds, moving along a wall corrects both ways and cancels, so "
         "walls add little to Q");
  // grasp
  t.real("model.q_threshold", &P::q_threshold, 1.0, Bounds::above(0), "1",
         "Q level of the grasp (unit by choice; everything feeding Q is scaled to it)");
  t.real("model.q_width", &P::q_width, 0.05, Bounds::above(0), "1",
         "softness of the threshold: g = logistic((Q - q_threshold) / q_width); the robot slows as Q "
         "nears threshold and the grasp movement starts where g passes 1/2");
  t.real("model.q_tau", &P::q_tau, 3.0, Bounds::above(0), "s",
         "leak of Q: only sustained circling reaches the threshold (Q saturates at bias_rate q_tau u), "
         "an interrupted circle is forgotten in a few s");
  t.real("model.bias_rate", &P::bias_rate, 0.6, Bounds::at_least(0), "1/s",
         "designer's bias: at full turn-towards activity Q would reach threshold after ~30 steps "
         "(0.6 q_tau (1 - exp(-3/q_tau)) = 1.1); circling in the arena is rarely at full activity, "
         "and a single peg is grasped after ~40 steps (Table 1 'before': ~40 steps). 0.45 left "
         "arena encounters at Q ~0.97 (measured)");
  t.real("model.smm_q_gain", &P::smm_q_gain, 6.0, Bounds::at_least(0), "1/s",
         "gain of the SMM onto Q (c sum_j w_j a_j / sum_j a_j, a weighted mean weight <= eta/epsilon): a "
         "fully formed association (mean weight ~0.5) adds ~3/s, five times the designer's bias, so after "
         "learning the association, not the bias, sets when the robot grasps ([S] 2.3: the bias 'should "
         "be tuned'). Measured (docs/model-smm.md, 'The paper's single value system'): 2 / 4 / 6 / 8 give "
         "small pegs 12.4 / 8.2 / 6.1 / 4.1 steps around after learning (23.5 before)");
  t.real("model.leave_q_inhibition", &P::leave_q_inhibition, 1.0, Bounds::at_least(0), "1/s",
         "the avoid drive L drains Q: avoiding and grasping are opposite uses of the same encounter");
  t.real("model.grasp_brake", &P::grasp_brake, 0.5, Bounds::closed(0, 1), "1",
         "fraction of locomotion the grasp process inhibits as g rises, before the movement starts");
  t.real("model.arm_up", &P::arm_up, 128, Bounds::closed(0, 255), "raw 0..255",
         "arm raised (travel and carry); mid-scale of 0 (bottom back) .. 255 (bottom forward)");
  t.real("model.arm_down", &P::arm_down, 250, Bounds::closed(0, 255), "raw 0..255",
         "arm lowered to the floor in front");
  t.real("model.arm_tolerance", &P::arm_tolerance, 12, Bounds::above(0), "raw",
         "arm counted at its target within this");
  t.real("model.gripper_closed", &P::gripper_closed, 255, Bounds::closed(0, 255), "raw 0..255",
         "gripper target while grasping (closes until the peg stops it)");
  t.real("model.barrier_threshold", &P::barrier_threshold, 128, Bounds::closed(0, 255), "raw 0..255",
         "optical barrier: something between the fingers");
  t.real("model.orient_speed", &P::orient_speed, 0.03, Bounds::at_least(0), "m/s per unit",
         "turn on the spot to centre the object (per unit front balance, or per rad of IR bearing)");
  t.real("model.centre_min", &P::centre_min, 0.05, Bounds::open(0, 1), "fraction of 1023",
         "both front sensors (2, 3) must read above this before the arm is lowered");
  t.real("model.approach_min", &P::approach_min, 0.22, Bounds::open(0, 1), "fraction of 1023",
         "approach window, far end: the barrier of the lowered gripper crosses ~22 mm ahead of the body "
         "(world geometry), so a near surface at 7.5-22.5 mm puts both a 1.5 and a 3 cm peg across it; "
         "with the world's IR law 1023 (1 - d/40 mm)^2 that is ~200..680 raw; window ~225..560 raw");
  t.real("model.approach_max", &P::approach_max, 0.55, Bounds::open(0, 1), "fraction of 1023",
         "approach window, near end (~10.5 mm): closer than this the robot backs off before lowering "
         "and while creeping");
  t.real("model.centre_tolerance", &P::centre_tolerance, 0.07, Bounds::open(0, 1), "1",
         "centred when |x2 - x3| / (x2 + x3) is below this: a 3 cm peg leaves only ~6 mm to each "
         "finger of the 42 mm opening, so the balance must be tight (0.15: a robot coming from the side "
         "ended orienting while still turning and closed the fingers on a 3 cm peg's edge, no grip)");
  t.real("model.creep_speed", &P::creep_speed, 0.01, Bounds::at_least(0), "m/s",
         "slow approach with the lowered gripper until the barrier sees the peg; also the speed of "
         "backing off (too close before lowering, and while releasing)");
  t.integer("model.orient_max_steps", &P::orient_max_steps, 30, Bounds::at_least(1), "steps",
            "give up orienting after 3 s (object lost)");
  t.integer("model.lower_max_steps", &P::lower_max_steps, 40, Bounds::at_least(1), "steps",
            "the arm needs ~2 s to travel 120 raw; go on after 4 s in any case");
  t.integer("model.creep_max_steps", &P::creep_max_steps, 30, Bounds::at_least(0), "steps",
            "creep at most 3 cm (3 s at creep_speed)");
  t.integer("model.close_steps", &P::close_steps, 10, Bounds::at_least(1), "steps",
            "time given to the gripper to close");
  t.integer("model.lift_steps", &P::lift_steps, 30, Bounds::at_least(1), "steps",
            "time given to the arm to lift before the weight sensor decides");
  t.integer("model.release_steps", &P::release_steps, 10, Bounds::at_least(1), "steps",
            "time to open the gripper before moving on");
  t.real("model.weight_threshold", &P::weight_threshold, 60, Bounds::closed(0, 255), "raw 0..255",
         "value signal v = smoothstep ramp of the weight sensor centred here (exactly 0 below "
         "threshold - width, so Eq. 4 is silent without a lift); a lifted 3 g peg reads ~150 in the world");
  t.real("model.weight_width", &P::weight_width, 10, Bounds::above(0), "raw", "half width of the v ramp");
  t.real("model.fail_value_gain", &P::fail_value_gain, 0.0, Bounds::closed(0, 1), "1",
         "value of a failed lift (peg in the fingers, arm lifting, weight low) for the SMM -> avoid "
         "association; 0 (default) is the paper's single value system ([S] 3: 'weights are only modified "
         "if the peg is liftable'); > 0 is a DEVIATION, measured to push both sizes away alike and to "
         "cost the two step claims (docs/model-smm.md)");

  t.real("model.value_memory", &P::value_memory, 0.8, Bounds::closed(0, 1), "1/step",
         "both value systems decay with this retention after their event (~5 steps): the harness "
         "takes a lifted peg one step after the lift (the weight is sensed once), so a lift and a "
         "failed lift then weigh alike in Eq. 4");

  // avoid drive
  t.real("model.leave_tau", &P::leave_tau, 2.0, Bounds::above(0), "s",
         "leak of the avoid drive L: long enough to turn away and get clear of the peg");
  t.real("model.leave_fail_drive", &P::leave_fail_drive, 5.0, Bounds::at_least(0), "1/s",
         "a failed lift drives L up (about 1 in 0.2 s): the robot moves on after failing");
  t.real("model.smm_leave_gain", &P::smm_leave_gain, 2.0, Bounds::at_least(0), "1/s",
         "gain of the SMM onto the avoid drive L (same normalized form as for Q)");
  t.real("model.assoc_competition", &P::assoc_competition, 1.0, Bounds::closed(0, 1), "1",
         "DEVIATION (paper silent on how the two associations combine): Q gets k_Q (G - c A) and L gets "
         "k_L max(0, A - c G), G / A the grasp / avoid associations of the current map activity; 1 = the "
         "net association decides; 0 = independent pathways (one failed lift can then silence grasping "
         "everywhere while the map does not separate the pegs)");
  t.real("model.leave_turn_inhibition", &P::leave_turn_inhibition, 1.0, Bounds::closed(0, 1), "1",
         "DEVIATION [S] 2.3 ('if not it moves on'): the avoid drive L inhibits turn towards object by "
         "(1 - this L), so that after a failed lift the robot leaves the peg instead of circling it "
         "again at once (measured: without it the robot re-grasped the same large peg 3-5 times)");
  t.real("model.leave_turn_gain", &P::leave_turn_gain, 0.1, Bounds::at_least(0), "m/s",
         "L turns away from the side of the contact, overriding turn towards object at L ~ 1; 0.1 "
         "(was 0.05) with the slower forward_speed, so the robot gets clear of a left peg");
  t.real("model.leave_forward_gain", &P::leave_forward_gain, 0.02, Bounds::at_least(0), "m/s",
         "extra forward speed while leaving: 0.02 (was 0) makes up for the slower forward_speed and "
         "turn_slowdown, so the robot moves off the peg instead of turning in place");

  // bring to nest
  t.real("model.nest_gain", &P::nest_gain, 0.05, Bounds::at_least(0), "m/s",
         "phototaxis: turn towards the brighter side, full-scale difference -> 0.05 m/s per wheel");
  t.real("model.nest_base_activity", &P::nest_base_activity, 0.05, Bounds::closed(0, 1), "1",
         "bring to nest always runs; with nothing lifted its influence is this small fraction");
  t.real("model.nest_release_light", &P::nest_release_light, 0.9, Bounds::closed(0, 1), "fraction of 1023",
         "the nest is reached when the brightest front ambient sensor exceeds this: put the peg down");

  // SMM
  t.integer("model.smm_rows", &P::smm_rows, 10, Bounds::at_least(1), "units",
            "SMM grid rows (paper silent; 10x10 as in Fig 5)");
  t.integer("model.smm_cols", &P::smm_cols, 10, Bounds::at_least(1), "units", "SMM grid columns");
  t.integer("model.smm_history", &P::smm_history, 10, Bounds::at_least(1), "steps",
            "length of the angular velocity vector ([S]: 10-dimensional)");
  t.real("model.smm_beta", &P::smm_beta, 0.8, Bounds::open(0, 1), "1",
         "[S] Eq. 3 leak beta: time constant ~5 steps, longer than the IR-noise oscillation of the "
         "moving-along path, shorter than an encounter");
  t.real("model.smm_ir_scale", &P::smm_ir_scale, 64, Bounds::above(0), "raw per input unit",
         "DEVIATION [S] 'raw signals': IR enters as ir/64. Eq. 3 has no width, so the input scale is "
         "the tuning width: raw 0..1023 would make exp(-1/2 ||w-in||^2) zero for every unit. 128: the "
         "lateral reading while circling a 3 cm peg (~170 raw) and a 1.5 cm one (~90-130 raw, the "
         "diagonal sensor then up to ~400) differ by about one unit; 256 made them alike (cos 0.98), 64 "
         "left every unit silent (circling trace ~0.001, nothing learned) with the 10 omega inputs. 64 "
         "(was 128) with smm_omega_average: the map's activation at the end of circling separates "
         "the sizes 0.82 after learning (128: 0.54; leave-one-out, harness, 6 trials), Fig 5 Jaccard "
         "0.51 -> 0.14 (128: 0.78 -> 0.29) (sweeps in docs/model-smm.md)");
  t.real("model.smm_omega_scale", &P::smm_omega_scale, 0.02, Bounds::above(0), "m/s per input unit",
         "DEVIATION: angular velocity (v_l - v_r) enters as omega/0.02 m/s. With the slower, smooth "
         "moving along (turn_slowdown) a single peg is circled at omega 0.025 (3 cm) / 0.033 m/s "
         "(1.5 cm), sd 0.01-0.02; at 0.1 m/s per unit (the old value, set for a jagged path with sd "
         "0.065) the whole circling range was 0.3 units, invisible to the map");
  t.boolean("model.smm_omega_average", &P::smm_omega_average, true,
            "DEVIATION [S] (10-dimensional angular velocity input): true = the map sees one input, the "
            "mean of the smm_history angular velocities; false = the paper's vector. The 10 noisy "
            "values dominate the Eq. 3 distance over the 8 IR values that carry the size (with "
            "smm_ir_scale 64, harness 6 trials: activation separates the sizes 0.82 after learning, "
            "0.71 with the 10 values)");
  t.real("model.som_rate", &P::som_rate, 0.1, Bounds::closed(0, 1), "1/step", "initial Kohonen learning rate");
  t.real("model.som_rate_final", &P::som_rate_final, 0.01, Bounds::closed(0, 1), "1/step",
         "final Kohonen rate: stays > 0 so the map can restructure (paper: new pegs -> new mapping)");
  t.real("model.som_radius", &P::som_radius, 3.0, Bounds::above(0), "grid units", "initial neighbourhood sd");
  t.real("model.som_radius_final", &P::som_radius_final, 0.7, Bounds::above(0), "grid units", "final neighbourhood sd");
  t.real("model.som_decay_steps", &P::som_decay_steps, 2000, Bounds::above(0), "learning steps",
         "exponential time constant of rate and radius schedules (about 50 circled pegs)");
  t.boolean("model.smm_gate_persistent_turn", &P::smm_gate_persistent_turn, true,
            "DEVIATION: the Kohonen gain and the circling trace are the contact trace times the "
            "persistent turn activity (the same signal that feeds Q), so the map organizes on circling "
            "pegs ('as the robot circles around pegs the SMM gets inputs'), not on moving along walls or "
            "bumping into things; false = contact trace alone");
  t.real("model.trace_rate", &P::trace_rate, 0.2, Bounds::closed(0, 1), "1/step",
         "how fast the circling trace follows the SMM activation while circling (~0.5 s)");
  t.boolean("model.smm_circling_trace", &P::circling_trace, true,
            "DEVIATION [S] Eq. 4: use the SMM activation held from circling (true) instead of a_j(t) at "
            "the moment of the value signal (false, literal); the grasp movement between the two takes "
            "several seconds in which the map sees a stationary robot");

  // Eq. 4
  t.real("model.eta", &P::eta, 0.05, Bounds::closed(0, 1), "1/step", "[S] Eq. 4 learning rate");
  t.real("model.epsilon", &P::epsilon, 0.02, Bounds::closed(0, 1), "1/step",
         "[S] Eq. 4 decay (bidirectional active forgetting); eta/epsilon bounds the weights");
  return t;
}

}  // namespace

const ParamTable<SmmParams>& smm_param_table() {
  static const ParamTable<SmmParams> table = build();
  return table;
}

std::string validate(const SmmParams& p) {
  std::string out;
  auto add = [&out](const std::string& s) { out += (out.empty() ? "" : "; ") + s; };
  for (const auto& spec : smm_param_table().specs())
    if (auto problem = spec.check(smm_param_table().get(p, spec.key)); !problem.empty())
      add(fmt::format("{} = {}: {}", spec.key, format_value(smm_param_table().get(p, spec.key)), problem));
  if (p.som_radius_final > p.som_radius) add("model.som_radius_final must not exceed model.som_radius");
  if (p.som_rate_final > p.som_rate) add("model.som_rate_final must not exceed model.som_rate");
  if (p.arm_up == p.arm_down) add("model.arm_up and model.arm_down must differ");
  return out;
}

}  // namespace categorize::smm
