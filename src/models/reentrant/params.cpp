// src/models/reentrant/params.cpp: the [H] model parameter table (keys, defaults, units, reasons).
#include "models/reentrant/params.h"

namespace categorize::reentrant {

const ParamTable<ReentrantParams>& reentrant_param_table() {
  static const ParamTable<ReentrantParams> table = [] {
    ParamTable<ReentrantParams> t;
    using P = ReentrantParams;
    t.real("model.alpha", &P::alpha, 0.15, Bounds::open(0, 1), "1",
           "[H] Eq. 2 attack. alpha = 1 - beta so the fixed point alpha I/(1-beta) equals the input I (activities stay in 0..1).");
    t.real("model.beta", &P::beta, 0.85, Bounds::open(0, 1), "1",
           "[H] Eq. 2 decay; time constant -step/ln(beta) = 0.62 s: smooths sensor noise, bridges the ~1 s between foveating an object and feeling it.");
    t.real("model.eta", &P::eta, 0.02, Bounds::at_least(0), "1/step",
           "[H] Eq. 3 learning rate; an exploration holds the object for ~8 value-on steps before the lift. Measured with the focus gate (docs/model-reentrant.md, 'Binding the eye to the touched object'): 0.03 makes the robot ignore plain objects from about the 5th on (first 5 explored 88 %), 0.02 from about the 7th, as in [H]. 0 disables learning.");
    t.real("model.epsilon", &P::epsilon, 0.2, Bounds::at_least(0), "1/step",
           "[H] Eq. 3 decay; sets the weight fixed point eta a_j / epsilon = 0.1 a_j. Measured (docs/model-reentrant.md): with fixed point 0.05 (epsilon 0.4) learning stopped early and the Fig 10/11 weights stayed weak; with fixed point 0.2 (epsilon 0.1), or 0.1 with the weaker lateral inhibition 0.02, the two feature maps excite each other into a runaway with both categories active.");
    t.boolean("model.reentry", &P::reentry, true,
              "Reentrant connections between the visual and haptic feature maps (the classification couple); false: the maps are uncoupled.");
    t.boolean("model.value_gating", &P::value_gating, true,
              "true: learning gated by the value signal v(t) ([H] Eq. 3); false: v = 1, learn always.");
    t.real("model.noise", &P::noise, 0.01, Bounds::at_least(0), "activity",
           "sd of Gaussian noise added to every feature-map input each step (unit activity noise).");
    t.real("model.step", &P::step, 0.1, Bounds::above(0), "s",
           "Control step; used only by the wander process.");
    t.real("model.w0_reentry", &P::w0_reentry, 0.005, Bounds::at_least(0), "1",
           "Initial reentrant weight: small, so V and H are nearly uncoupled before learning.");
    t.real("model.w0_attention", &P::w0_attention, 0.005, Bounds::at_least(0), "1",
           "Initial feature -> attention weight: small, so VA2/HA2 barely modulate before learning; Eq. 3 growth is proportional to it.");
    t.integer("model.attention_areas", &P::attention_areas, 3, Bounds::closed(1, 5), "areas",
              "Areas from each end of a feature map projecting onto the attention map: 1..n onto the inhibitory, 11-n..10 onto the excitatory population ([H] 3 names only non-textured / non-conductive areas for the inhibitory one and strongly textured / conductive ones for the excitatory one); the middle areas project nowhere. 3, not 5 (every area): a lifted striped peg, partly out of view, codes texture ~0.5 (areas 4-6), drove the inhibitory population during conductive holds, and Eq. 3's decay then eroded the learned V1 -> VA2inh weights; late plain explored 12.5-19.9 % against 18.6-26.2 % on seeds 1-5 (docs/model-reentrant.md).");
    t.real("model.feature_sigma", &P::feature_sigma, 0.06, Bounds::above(0), "coded value",
           "Feature-map tuning width; value 0 is centred on area 1, value 1 on area 9 (0.125 per area), so V1/H1 and V9/H9 do not overlap.");
    t.real("model.skin_sigma", &P::skin_sigma, 0.12, Bounds::above(0), "IR fraction",
           "Tuning width of the 10 skin units per IR sensor (preferred 0.1 .. 1.0).");
    t.real("model.skin_threshold", &P::skin_threshold, 0.03, Bounds::closed(0, 1), "IR fraction",
           "IR reading (fraction of 1023) below which the skin is silent: ignores IR noise and far reflections.");
    t.integer("model.lateral_exc_radius", &P::lateral_exc_radius, 3, Bounds::at_least(0), "units",
              "Local excitation radius in the feature maps ([H] 3.2).");
    t.real("model.lateral_exc", &P::lateral_exc, 0.04, Bounds::at_least(0), "1",
           "Local excitatory weight; 6 neighbours x 0.04 keeps the loop gain well below 1.");
    t.integer("model.lateral_inh_radius", &P::lateral_inh_radius, 99, Bounds::at_least(0), "units",
              "Lateral inhibition reaches units up to this distance ([H] 3.2); 99 = the whole map, so only the sensory-driven centre of activity survives and Eq. 3 cannot recruit far units (its fixed point eta a_j/epsilon does not depend on a_i).");
    t.real("model.lateral_inh", &P::lateral_inh, 0.05, Bounds::at_least(0), "1",
           "Lateral inhibitory weight (magnitude), global (DEVIATION 3): keeps the reentry at the epsilon fixed point selective, one category at a time; measured 0.03 runs away, 0.04 about the same claims as 0.05, 0.1 ignores later.");
    t.real("model.object_level", &P::object_level, 0.3, Bounds::open(0, 1), "brightness",
           "Fovea pixels whose 3x3 neighbourhood is brighter than this (77 raw) are object surface; the texture is the Sobel edge energy over them only, so a plain peg's outline against the floor is not texture. World: floor 55, walls <= 90, dark stripes >= 100, white 235.");
    t.real("model.fovea_min_pixels", &P::fovea_min_pixels, 40, Bounds::above(0), "px",
           "Number of object-surface pixels in the 20x20 fovea for the visual feature map to get its full input (fewer: proportionally less).");
    t.real("model.texture_floor", &P::texture_floor, 0.04, Bounds::at_least(0), "edge energy",
           "Interior edge energy coded as texture 0. Measured in the world: plain pegs 0.02..0.03 at 5..16 cm.");
    t.real("model.texture_ref", &P::texture_ref, 0.2, Bounds::above(0), "edge energy",
           "Interior edge energy coded as full texture (1). Measured: striped pegs 0.19 (held, 5 cm) .. 0.54 (12 cm).");
    t.real("model.bright_threshold", &P::bright_threshold, 0.09, Bounds::at_least(0), "brightness",
           "Centre-minus-surround brightness below which a periphery cell is not a bright spot; in the world's images grey walls reach < 0.08, a white or striped peg within 40 cm > 0.1.");
    t.integer("model.bright_surround", &P::bright_surround, 2, Bounds::at_least(1), "cells",
              "Surround radius of the bright-spot operator (5x5 periphery cells = 40x40 px).");
    t.real("model.bright_ref", &P::bright_ref, 0.25, Bounds::above(0), "brightness",
           "Bright-spot drive coded as full VA1 input (clipped at 1).");
    t.real("model.eye_threshold", &P::eye_threshold, 0.05, Bounds::at_least(0), "1",
           "|VA1| peak below which nothing is attended: the eye returns to the image centre.");
    t.integer("model.eye_window", &P::eye_window, 8, Bounds::at_least(1), "px",
              "Half size of the window where the saccade target is refined to the brightness centroid.");
    t.integer("model.focus_radius", &P::focus_radius, 2, Bounds::at_least(0), "cells",
              "VA1 cells within this radius of the attended peak drive the wheel motor map (focus of attention).");
    t.boolean("model.eye_hold", &P::eye_hold, true,
              "While the arm is down exploring (HA1 arm group above 0.5), the eye makes no saccade and stays on the attended spot, as the body holds still (DEVIATION 11): otherwise the learned suppression of a plain peg being explored sent the eye to a striped one nearby and Eq. 3 grew the crossed reentrant weights (26 of 65 plain-hold steps with V9 > 0.2 in a seed-1 trace).");
    t.real("model.attention_persistence", &P::attention_persistence, 1.0, Bounds::at_least(0), "1",
           "When the eye picks the strongest |VA1| cell, cells in the previous focus count (1 + this) times: attention stays on one object rather than hopping between spots of similar strength (which makes the body oscillate).");
    t.real("model.va1_gain", &P::va1_gain, 1.0, Bounds::above(0), "1",
           "Tonic gain of VA1 on its sensory drive.");
    t.real("model.va2_inh_gain", &P::va2_inh_gain, 3.0, Bounds::at_least(0), "1",
           "Prewired VA2 inhibitory -> VA1 total weight: mean inhibitory activity above 1/3 turns VA1 negative (loop broken, robot turns away).");
    t.real("model.va2_exc_gain", &P::va2_exc_gain, 1.5, Bounds::at_least(0), "1",
           "Prewired VA2 excitatory -> VA1 total weight (enhances the loop).");
    t.real("model.ha1_gain", &P::ha1_gain, 1.0, Bounds::above(0), "1",
           "Tonic gain of HA1 on its sensory drive.");
    t.real("model.ha2_inh_gain", &P::ha2_inh_gain, 3.0, Bounds::at_least(0), "1",
           "Prewired HA2 inhibitory -> HA1 total weight.");
    t.real("model.ha2_exc_gain", &P::ha2_exc_gain, 1.5, Bounds::at_least(0), "1",
           "Prewired HA2 excitatory -> HA1 total weight.");
    t.real("model.v_explore", &P::v_explore, 0.04, Bounds::at_least(0), "m/s",
           "Default forward drive with nothing attended.");
    t.real("model.v_approach", &P::v_approach, 0.05, Bounds::at_least(0), "m/s",
           "Approach speed toward an attended spot straight ahead at the horizon (far).");
    t.real("model.v_creep", &P::v_creep, 0.01, Bounds::at_least(0), "m/s",
           "Approach speed when the attended spot is near_rows or more below the horizon (object a few cm ahead): 1 mm per step, so the skin (4 cm range) can stop the robot with the object in the gripper's reach.");
    t.real("model.near_rows", &P::near_rows, 50, Bounds::above(0), "px",
           "The approach speed falls linearly from v_creep + v_approach at the horizon (image row camera.horizon_row) to v_creep this many rows below it: a bright spot high in the image is far, low is near ([H] 3.2: location of activity -> translation).");
    t.real("model.v_back", &P::v_back, 0.04, Bounds::at_least(0), "m/s",
           "Back-off speed when the haptic loop is inhibited at the front.");
    t.real("model.v_max", &P::v_max, 0.1, Bounds::above(0), "m/s",
           "Wheel speed limit.");
    t.real("model.k_rot_visual", &P::k_rot_visual, 2.5, Bounds::at_least(0), "rad/s",
           "Rotation rate per unit of lateral wheel-map activity from VA1.");
    t.real("model.k_rot_haptic", &P::k_rot_haptic, 2.0, Bounds::at_least(0), "rad/s",
           "Rotation rate per unit of lateral wheel-map activity from HA1 (bring the object to the front).");
    t.real("model.brake_gain", &P::brake_gain, 1.1, Bounds::at_least(0), "1",
           "Forward drive is multiplied by 1 - brake_gain * (front skin pressure) - barrier, clipped at 0: the robot stops when the two centre sensors read ~600 each (object centre ~40 mm from the body centre), inside the window 36..46 mm where the lowered gripper's barrier sees a 1.5 cm peg (measured in the world at 01:00 UTC, grip centre 38 mm; recalibrate if the body geometry changes).");
    t.real("model.wheel_base", &P::wheel_base, 0.053, Bounds::above(0), "m",
           "Distance between the wheels (Khepera).");
    t.real("model.wander_sd", &P::wander_sd, 0.6, Bounds::at_least(0), "rad/s",
           "Stationary sd of the Ornstein-Uhlenbeck wander bias on rotation (exploration; breaks symmetric wall contacts).");
    t.real("model.wander_tau", &P::wander_tau, 2.0, Bounds::above(0), "s",
           "Correlation time of the wander bias.");
    t.real("model.arm_up", &P::arm_up, 130, Bounds::closed(0, 255), "raw 0..255",
           "Arm target when HA1 gives no lowering drive (carrying / travelling position).");
    t.real("model.arm_down", &P::arm_down, 255, Bounds::closed(0, 255), "raw 0..255",
           "Arm target at full lowering drive (bottom forward, over the object).");
    t.real("model.arm_feedback_onset", &P::arm_feedback_onset, 0.5, Bounds::open(0, 1), "1",
           "Arm proprioceptors tuned to a lowering above this excite HA1 ([H] 3.3 positive feedback): no drive at rest, a latch once contact has brought the arm half down (it then commits to the full lowering), the wheels hold still and the gripper (driven by this group) closes as the arm comes down.");
    t.real("model.arm_gain", &P::arm_gain, 1.1, Bounds::at_least(0), "1",
           "Arm motor map drive per unit of HA1 front + arm-group activity: full lowering at the same front contact where the wheels stop (1/1.1 ~ 0.9), so the arm comes down as the robot arrives.");
    t.real("model.lift_gain", &P::lift_gain, 1.0, Bounds::at_least(0), "1",
           "How strongly holding (barrier and closed gripper) cancels the lowering drive: the arm lifts the grasped object.");
    t.real("model.focus_memory", &P::focus_memory, 0.97, Bounds::closed(0, 0.999), "1/step",
           "0 = off (the skin alone lowers the arm). > 0: the front skin lowers the arm only as far as the eye has focused a near object ([H] 1: 'once it has visually focused an object the robot starts exploring it'); the retention per step of that focus trace (0.97: ~3 s).");
    t.real("model.focus_floor", &P::focus_floor, 0.4, Bounds::at_least(0), "activity",
           "With the focus gate: attended VA1 activity below which the spot does not count as focused; a learned VA2 suppression that holds VA1 below it stops the exploration. 0.4 is below the unlearned near spots (0.5-0.9); at 0.3 a plain peg whose VA1 learning held at 0.3-0.5 was still explored. Measured, 20 trials x seeds 1-10 (docs/model-reentrant.md, 'The focus floor'): claims 91 / 96 / 99 / 97 of 140 at 0.3 / 0.35 / 0.4 / 0.45, late plain explored 17.0 / 14.7 / 13.9 / 12.4 %; on seeds 11-20 (not used to choose) 0.3 / 0.4 tie at 95 claims, late plain 17.3 / 13.7 %, step caps 7 / 2. Cost: H1 -> HA2inh grows less as fewer plain pegs are explored.");
    t.real("model.focus_ref", &P::focus_ref, 0.7, Bounds::above(0), "activity",
           "With the focus gate: attended VA1 activity that counts as fully focused (focus = (VA1 - floor) / (ref - floor), clamped); unlearned spots of near objects measure 0.5-0.9.");
    t.real("model.skin_eye_gain", &P::skin_eye_gain, 10, Bounds::at_least(0), "1",
           "0 = off. > 0: a front IR sensor's proximity multiplies the saccade score of near image cells at its azimuth by 1 + gain x proximity, so the eye binds to the object the skin reports (not in [H]).");
    t.real("model.skin_eye_width", &P::skin_eye_width, 25, Bounds::above(0), "deg",
           "Gaussian azimuth width of the skin's pull on the eye: the front (+-10 deg) and diagonal (+-45 deg) sensors' sectors overlap.");
    t.real("model.felt_level", &P::felt_level, 0.5, Bounds::open(0, 1), "activity",
           "The lift of a held object starts once the haptic feature map's peak activity has passed this level and is complete at full activity (1): the object is explored (held, value on) until the map has responded to it, ~1.2 s at beta 0.85, so every exploration gives learning a comparable value-on time (measured ~10 value-on steps; with the former ramp from 0 the lift began at once and gave ~4).");
    t.real("model.grip_gain", &P::grip_gain, 1.0, Bounds::at_least(0), "1",
           "Gripper motor map drive per unit of HA1 arm-group + gripper-group activity.");
    t.real("model.grip_hold_level", &P::grip_hold_level, 0.65, Bounds::open(0, 1), "gripper fraction",
           "Gripper reading (fraction of 255) at which, with the barrier on, the object counts as held and the arm starts to lift; the world's fingers stop at 176 (0.69) on a 1.5 cm peg, so the lift waits for a complete grasp.");
    t.real("model.value_hold_gain", &P::value_hold_gain, 1.0, Bounds::at_least(0), "1",
           "Value units 0..9: gain on holding (barrier x gripper proprioception).");
    t.real("model.value_cond_gain", &P::value_cond_gain, 1.0, Bounds::at_least(0), "1",
           "Value units 10..19: gain on conductivity between the fingers.");
    t.real("model.frustration_beta", &P::frustration_beta, 0.98, Bounds::open(0, 1), "1",
           "Decay of the empty-grasp integrator (time constant 5 s): once triggered, the inhibition outlasts the lift by ~1 s, long enough to back out of IR range.");
    t.real("model.frustration_alpha", &P::frustration_alpha, 0.04, Bounds::open(0, 1), "1",
           "Attack of the empty-grasp integrator; input = max(arm stalled away from its demand, (fingers closed on nothing with the arm down, or fingers stalled short of their command) x (1 - barrier)): the proprioceptors, against the model's own last commands, report a grasp that cannot succeed (a wall, a corner, a missed object, a held object the arm cannot lift). Fixed point 2 x input (alpha / (1 - beta)): a blocked grasp (input 0.3..1) passes threshold + 1/gain, where HA1 inverts and the robot backs off; a normal approach and grasp feed it little.");
    t.real("model.frustration_threshold", &P::frustration_threshold, 0.4, Bounds::at_least(0), "1",
           "Empty-grasp level above which it inhibits HA1: ~1 s of fingers closed on nothing, ~2-4 s of an arm stalled at a wall.");
    t.real("model.frustration_gain", &P::frustration_gain, 8.0, Bounds::at_least(0), "1",
           "Inhibition per unit of empty-grasp level above threshold: subtracted from the HA1 gain (inverts it: gripper opens, arm lifts, the robot backs off and turns away from the contact) and multiplied into VA1 as 1 - level (silences vision without inverting it).");
    t.real("model.held_turn_after", &P::held_turn_after, 0.0, Bounds::at_least(0), "s",
           "DEVIATION [H] (paper silent; 0 = off, the default): once the empty-grasp inhibition has been above its threshold this long without a break, the robot turns on the spot (held_turn_rate for held_turn_time, in the direction of its wander). A held inhibition mostly lasts a few seconds, while the robot passes a touched plain peg (in 4000 steps of seed 1 trial 1: median 2.3 s, longest 15.6 s), but 30 s or more happens in 4-13 of 20 trials per seed; in the step-cap stalemates it lasts to the cap (20,000 steps), the robot standing where the back-off and the default forward drive cancel (docs/model-reentrant.md, section \"Held-out seeds for epsilon 0.12\").");
    t.real("model.held_turn_rate", &P::held_turn_rate, 1.5, Bounds::at_least(0), "rad/s",
           "Turn rate of the held-inhibition turn: the wheels at +-rate x wheel_base / 2 (0.04 m/s), within what the robot's other drives command.");
    t.real("model.held_turn_time", &P::held_turn_time, 2.0, Bounds::at_least(0), "s",
           "Length of the held-inhibition turn: 2 s at 1.5 rad/s is ~170 deg, the robot then faces away from what held it.");
    return t;
  }();
  return table;
}

ReentrantParams default_reentrant_params() { return reentrant_param_table().defaults(); }

}  // namespace categorize::reentrant
