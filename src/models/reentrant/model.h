// src/models/reentrant/model.h: the [H] reentrant visual-haptic categorization controller.
// It sees only a robot::Observation and returns a robot::Command (one 0.1 s control step).
//
// Fields (Table 1 unit counts), all preallocated at construction:
//   fovea 400 (20x20) and periphery 300 (20x15)            sensory maps, visual
//   VA1 300 (one unit per periphery cell), VA2 300           visual attention map (600)
//       VA2 = 150 inhibitory + 150 excitatory units
//   visual feature map V 100 = 10 areas x 10 along texture   V1 = plain .. V9 = textured
//   skin 80 (8 IR x 10), conductivity 100                    sensory maps, haptic
//   HA1 100 (10 groups: 8 skin sites, gripper, arm), HA2 100 haptic attention map (200)
//       HA2 = 50 inhibitory + 50 excitatory units
//   haptic feature map H 100 = 10 areas x 10 along conductivity (H1 none .. H9 metal)
//   wheel, arm, gripper motor maps 10 each; arm, gripper proprioceptors 10 each; value 20
//
// Equations (code locations in docs/model-reentrant.md):
//   [H] Eq. 1  attention maps VA2, HA2 (weighted sums of feature-map activity) and VA1, HA1
//              (sensory drive modulated by VA2 / HA2: see the DEVIATION in model.cpp)
//   [H] Eq. 2  feature maps V, H: leaky integrators over sensory + lateral + reentrant input
//   [H] Eq. 3  every learned projection: V<->H reentry, V->VA2, H->HA2, gated by v(t)
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>

#include "core/random.h"
#include "models/reentrant/params.h"
#include "neural/field.h"
#include "neural/hebbian.h"
#include "neural/population_code.h"
#include "robot/interface.h"
#include "vision/retina.h"

namespace categorize::reentrant {

// What the harness logs each step (no ground truth in here).
struct Probe {
  double v1 = 0, v9 = 0, h1 = 0, h9 = 0;                      // mean activity of areas V1, V9, H1, H9
  double va2_inh = 0, va2_exc = 0, ha2_inh = 0, ha2_exc = 0;  // mean activity of attention populations
  double value = 0;                                           // value signal v(t)
  // mean weights: XY = mean weight onto area X from area Y
  double V1H1 = 0, V9H9 = 0, V1H9 = 0, V9H1 = 0, H1V1 = 0, H9V9 = 0, H1V9 = 0, H9V1 = 0;
  double V1_VA2inh = 0, V9_VA2exc = 0, H1_HA2inh = 0, H9_HA2exc = 0;  // feature area -> attention population
  // extras for debugging the loops
  double texture = 0;      // coded fovea texture 0..1
  double fovea_gate = 0;   // how strongly the foveated spot drives V (0..1)
  double va1_peak = 0;     // signed VA1 activity at the attended cell
  double ha1_front = 0;    // summed HA1 activity of the front skin groups
  double arm_drive = 0;    // arm motor map decoded lowering 0..1
  double grip_drive = 0;   // gripper motor map decoded closure 0..1
  double frustration = 0;  // empty-grasp integrator
};

class ReentrantModel {
 public:
  static constexpr int kFeature = 100, kArea = 10;
  static constexpr int kVA1 = vision::kPeripheryUnits, kVA2Half = 150;
  static constexpr int kHA1 = 100, kHA2Half = 50, kGroup = 10;
  static constexpr int kSkin = robot::kIrCount * 10, kCond = 100, kMotor = 10, kValue = 20;

  ReentrantModel(const ReentrantParams& params, std::uint64_t seed);

  robot::Command step(const robot::Observation& obs);  // one control step; allocates nothing
  const Probe& probe() const { return probe_; }

  std::size_t unit_count() const;
  std::size_t connection_count() const;

  // read access for tests and figures
  const Eigen::VectorXf& visual_features() const { return visual_feature_map_.activity(); }
  const Eigen::VectorXf& haptic_features() const { return haptic_feature_map_.activity(); }
  const Eigen::VectorXf& va1() const { return va1_; }
  const Eigen::VectorXf& ha1() const { return ha1_; }
  const ReentrantParams& params() const { return p_; }
  neural::HebbianProjection& visual_to_va2_inh() { return v_to_va2_inh_; }
  neural::HebbianProjection& visual_to_va2_exc() { return v_to_va2_exc_; }
  neural::HebbianProjection& haptic_to_ha2_inh() { return h_to_ha2_inh_; }
  neural::HebbianProjection& haptic_to_ha2_exc() { return h_to_ha2_exc_; }
  neural::HebbianProjection& haptic_from_visual() { return h_from_v_; }
  neural::HebbianProjection& visual_from_haptic() { return v_from_h_; }

 private:
  void sense(const robot::Observation& obs);
  void update_feature_maps();
  void update_attention();
  robot::Command act(const robot::Observation& obs);
  void learn();
  void fill_probe();

  ReentrantParams p_;
  int attn_units_;  // feature units from each end onto VA2 / HA2 (model.attention_areas x kArea)
  Rng rng_;

  // population codes
  neural::PopulationCode feature_code_;  // 100 units, value 0 -> area 1 centre, 1 -> area 9 centre
  neural::PopulationCode skin_code_;     // 10 units per IR sensor, preferred 0.1 .. 1.0
  neural::PopulationCode level_code_;    // 10-unit motor / proprioceptor maps over [0, 1]

  // sensory maps
  vision::Periphery periphery_{};        // (300) block-mean brightness 0..1
  vision::Periphery bright_{};           // (300) bright-spot operator output
  vision::FoveaPatch fovea_{};           // (22x22) fovea with border
  Eigen::VectorXf fovea_units_;          // (400) fovea brightness 0..1
  Eigen::VectorXf spot_drive_;           // (300) VA1 sensory drive 0..1
  Eigen::VectorXf texture_code_;         // (100) population code of fovea texture, gated
  Eigen::VectorXf skin_;                 // (80)  8 IR sensors x 10
  Eigen::VectorXf conductivity_map_;     // (100) population code of conductivity x barrier
  Eigen::VectorXf arm_proprio_, gripper_proprio_;  // (10) each
  float skin_norm_ = 1;                  // sum of a skin code at full amplitude
  float level_norm_ = 1;                 // sum of a level code at full amplitude
  float cond_norm_ = 1;                  // sum of a feature code at full amplitude

  // feature maps ([H] Eq. 2) and their fixed weights
  neural::LeakyField visual_feature_map_, haptic_feature_map_;  // (100) each
  Eigen::MatrixXf lateral_;              // (100 x 100) local excitation / lateral inhibition
  Eigen::MatrixXf cond_to_haptic_;       // (100 x 100) conductivity map -> H, topographic
  Eigen::VectorXf v_input_, h_input_;    // (100) scratch
  Eigen::VectorXf noise_;                // (100) scratch

  // learned projections ([H] Eq. 3)
  neural::HebbianProjection h_from_v_;       // (100 x 100) H <- V
  neural::HebbianProjection v_from_h_;       // (100 x 100) V <- H
  neural::HebbianProjection v_to_va2_inh_;   // (150 x 50) VA2 inh <- V areas 1-5
  neural::HebbianProjection v_to_va2_exc_;   // (150 x 50) VA2 exc <- V areas 6-10
  neural::HebbianProjection h_to_ha2_inh_;   // (50 x 50)  HA2 inh <- H areas 1-5
  neural::HebbianProjection h_to_ha2_exc_;   // (50 x 50)  HA2 exc <- H areas 6-10

  // attention maps ([H] Eq. 1)
  Eigen::VectorXf va2_;                  // (300) [inh 150 ; exc 150]
  Eigen::VectorXf ha2_;                  // (100) [inh 50 ; exc 50]
  Eigen::MatrixXf va1_from_va2_;         // (300 x 300) prewired, -inh / +exc
  Eigen::MatrixXf ha1_from_ha2_;         // (100 x 100) prewired
  Eigen::MatrixXf ha1_from_skin_;        // (100 x 80)  topographic
  Eigen::MatrixXf ha1_from_cond_;        // (100 x 100) onto the gripper group
  Eigen::MatrixXf ha1_from_arm_;         // (100 x 10)  onto the arm group
  Eigen::VectorXf va1_mod_, ha1_mod_;    // (300), (100) modulation from VA2 / HA2
  Eigen::VectorXf ha1_drive_;            // (100) sensory drive of HA1
  Eigen::VectorXf va1_, ha1_;            // (300), (100)
  Eigen::VectorXf va1_focus_;            // (300) VA1 inside the focus of attention

  // motor maps
  Eigen::MatrixXf wheel_from_va1_;       // (10 x 300) azimuth topography
  Eigen::MatrixXf wheel_from_ha1_;       // (10 x 100) body-site topography (skin groups only)
  Eigen::VectorXf wheel_visual_, wheel_haptic_, wheel_map_;  // (10)
  Eigen::VectorXf arm_map_, gripper_map_;                    // (10)
  std::array<double, kMotor> wheel_sin_{}, wheel_cos_{};     // preferred headings
  std::array<std::array<float, kVA1>, 4> skin_eye_{};        // pull of IR sensors 1-4 on each VA1 cell
  double wheel_norm_ = 1;

  // value map
  Eigen::VectorXf value_map_;            // (20)
  float value_ = 0;

  // slow state
  double frustration_ = 0;               // empty-grasp integrator
  long held_steps_ = 0;                  // steps the empty-grasp inhibition has been held
  long turn_steps_ = 0;                  // steps left of a held-inhibition turn
  double turn_sign_ = 1;
  double arm_command_level_ = 0;         // last arm lowering command 0..1 (efference copy)
  double grip_command_level_ = 0;        // last gripper closing command 0..1 (efference copy)
  double last_grip_pos_ = 0;             // last gripper reading 0..1
  double last_arm_pos_ = 0;              // last arm reading, as a lowering (may be < 0)
  double barrier_trace_ = 0;             // decaying trace of the optical barrier
  double focus_trace_ = 0;               // trace of the focus on a near object (model.focus_memory)
  double wander_ = 0;                    // OU rotation bias, rad/s
  double wander_decay_ = 0, wander_kick_ = 0;
  float fovea_gate_ = 0, texture_ = 0;
  int attended_cell_ = -1;

  Probe probe_;
};

}  // namespace categorize::reentrant
