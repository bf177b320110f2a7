// src/models/reentrant/params.h: parameters of the [H] reentrant model. Every constant the
// model uses is here, declared once in reentrant_param_table() with default, unit, range and
// reason (docs/model-reentrant.md lists them with the paper's silence they fill).
#pragma once
#include <cstdint>

#include "core/params.h"
#include "robot/interface.h"

namespace categorize::reentrant {

struct ReentrantParams {
  // [H] Eq. 2 / Eq. 3
  double alpha = 0;          // attack of the feature-map leaky integrators, 1
  double beta = 0;           // decay of the feature-map leaky integrators, 1
  double eta = 0;            // Hebbian learning rate, 1/step
  double epsilon = 0;        // Hebbian decay, 1/step
  bool reentry = true;       // reentrant connections between the feature maps on/off
  bool value_gating = true;  // false: v(t) = 1 (learn always)
  double noise = 0;          // feature-map input noise sd, activity units
  double step = 0;           // control step, s
  // initial weights
  double w0_reentry = 0;     // initial reentrant weight, 1
  double w0_attention = 0;   // initial feature -> attention weight, 1
  int attention_areas = 0;   // areas from each end of a feature map onto VA2/HA2's populations
  // population codes
  double feature_sigma = 0;  // feature-map tuning width, coded value (0..1)
  double skin_sigma = 0;     // skin-map tuning width, IR fraction
  double skin_threshold = 0; // IR fraction below which the skin is silent
  // feature-map lateral connectivity
  int lateral_exc_radius = 0;
  double lateral_exc = 0;
  int lateral_inh_radius = 0;
  double lateral_inh = 0;
  // vision
  double object_level = 0;   // brightness above which a fovea pixel is object surface, 0..1
  double fovea_min_pixels = 0;  // interior pixels for a full fovea gate
  double texture_floor = 0;  // fovea edge energy coded as no texture, edge-energy units
  double texture_ref = 0;    // fovea edge energy coded as full texture, edge-energy units
  double bright_threshold = 0;
  int bright_surround = 0;   // cells
  double bright_ref = 0;     // bright-spot drive coded as full activity, brightness units
  double eye_threshold = 0;  // |VA1| below which the eye returns to rest, 1
  int eye_window = 0;        // half size of the saccade refinement window, px
  int focus_radius = 0;
  bool eye_hold = false;  // no saccade while the arm explores
  double attention_persistence = 0;  // selection bonus of the previous focus of attention, 1      // VA1 cells around the peak passed to the wheel map
  // attention maps
  double va1_gain = 0;       // tonic gain of VA1 on the sensory drive
  double va2_inh_gain = 0;   // prewired VA2 inhibitory -> VA1 total weight
  double va2_exc_gain = 0;   // prewired VA2 excitatory -> VA1 total weight
  double ha1_gain = 0;
  double ha2_inh_gain = 0;
  double ha2_exc_gain = 0;
  // motor maps and wheels
  double v_explore = 0;      // default forward drive, m/s
  double v_approach = 0;     // extra forward speed toward a bright spot, m/s
  double v_creep = 0;        // forward speed toward an attended spot near_rows below the horizon, m/s
  double horizon_row = robot::kDefaultHorizonRow;  // image row of the horizon: the robot's own camera mount, set
                                                  // from camera.horizon_row by the harness (not a model key)
  double near_rows = 0;      // rows below the horizon over which the approach slows to v_creep, px
  double v_back = 0;         // back-off speed under haptic inhibition, m/s
  double v_max = 0;          // wheel speed limit, m/s
  double k_rot_visual = 0;   // rad/s
  double k_rot_haptic = 0;   // rad/s
  double brake_gain = 0;     // 1
  double wheel_base = 0;     // m
  double wander_sd = 0;      // rad/s
  double wander_tau = 0;     // s
  double arm_up = 0;         // raw 0..255
  double arm_down = 0;       // raw 0..255
  double arm_feedback_onset = 0;  // lowering from which arm proprioception excites HA1, 1
  double arm_gain = 0;
  double lift_gain = 0;
  double felt_level = 0;     // haptic feature-map peak activity at which a held object is lifted, 1
  double focus_memory = 0;   // retention per step of the visual-focus trace that gates the arm (0 = no gate)
  double focus_floor = 0;    // attended VA1 activity below which a spot does not count as focused
  double focus_ref = 0;      // attended VA1 activity that counts as fully focused
  double skin_eye_gain = 0;  // pull of a front IR sensor's proximity on the saccade (0 = none)
  double skin_eye_width = 0; // azimuth width of that pull, deg
  double grip_gain = 0;
  double grip_hold_level = 0;  // gripper fraction counted as holding
  // value map
  double value_hold_gain = 0;
  double value_cond_gain = 0;
  // empty-grasp dynamics (walls)
  double frustration_beta = 0;
  double frustration_alpha = 0;
  double frustration_threshold = 0;
  double frustration_gain = 0;
  double held_turn_after = 0;  // s of held empty-grasp inhibition before a turn on the spot (0 = off)
  double held_turn_rate = 0;   // rad/s
  double held_turn_time = 0;   // s
};

const ParamTable<ReentrantParams>& reentrant_param_table();
// The table's defaults.
ReentrantParams default_reentrant_params();

}  // namespace categorize::reentrant
