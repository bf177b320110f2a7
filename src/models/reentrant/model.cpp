// src/models/reentrant/model.cpp: the [H] reentrant controller, one control step per call.
// Order within a step: sense (sensory maps) -> feature maps (Eq. 2, previous-step recurrent
// input) -> attention maps (Eq. 1) -> motor maps and command -> value map -> learning (Eq. 3).
#include "models/reentrant/model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace categorize::reentrant {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;
// IR sensor sites relative to the heading (left positive), as in robot/interface.h:
// 0..5 front left to right, 6 back right, 7 back left.
constexpr std::array<double, robot::kIrCount> kSkinSite = {90 * kDeg,  45 * kDeg,  10 * kDeg,   -10 * kDeg,
                                                           -45 * kDeg, -90 * kDeg, -170 * kDeg, 170 * kDeg};
constexpr int kGripperGroup = 8, kArmGroup = 9;

float clamp01(double x) { return static_cast<float>(x < 0 ? 0 : (x > 1 ? 1 : x)); }
double wrap(double a) { return std::remainder(a, 2 * kPi); }
// azimuth (left positive) of periphery column cx: a 90 degree lens over 160 px
double cell_azimuth(int k) {
  const double x = vision::cell_centre(k)[0] + 0.5;
  return std::atan((robot::kCameraWidth / 2.0 - x) / (robot::kCameraWidth / 2.0));
}
// front weight of a skin site: cos^4 of its angle in front, 0 behind the lateral axis
// (cos^16: the two centre sensors at +-10 deg count 0.78, the +-45 deg ones 0.004)
double front_weight(double site) { return std::fabs(site) < kPi / 2 ? std::pow(std::cos(site), 16) : 0.0; }

void check(const ReentrantParams& p) {
  std::string problems;
  for (const auto& spec : reentrant_param_table().specs()) {
    const auto problem = spec.check(reentrant_param_table().get(p, spec.key));
    if (!problem.empty()) problems += spec.key + ": " + problem + "\n";
  }
  if (p.arm_down == p.arm_up)
    problems += fmt::format("model.arm_down must differ from model.arm_up (both {})\n", p.arm_up);
  if (p.focus_ref <= p.focus_floor)
    problems += fmt::format("model.focus_ref ({}) must be above model.focus_floor ({})\n", p.focus_ref, p.focus_floor);
  if (!problems.empty()) throw std::invalid_argument(problems);
}
}  // namespace

ReentrantModel::ReentrantModel(const ReentrantParams& params, std::uint64_t seed)
    : p_((check(params), params)),
      attn_units_(params.attention_areas * kArea),
      rng_(seed),
      // value 0 -> unit 4.5 (centre of area 1), value 1 -> unit 84.5 (centre of area 9)
      feature_code_{kFeature, -4.5 / 80.0, 95.5 / 80.0, params.feature_sigma},
      skin_code_{10, 0.1, 1.0, params.skin_sigma},
      level_code_{kMotor, -0.25, 1.25, 0.12},
      fovea_units_(Eigen::VectorXf::Zero(vision::kFovea * vision::kFovea)),
      spot_drive_(Eigen::VectorXf::Zero(kVA1)),
      texture_code_(Eigen::VectorXf::Zero(kFeature)),
      skin_(Eigen::VectorXf::Zero(kSkin)),
      conductivity_map_(Eigen::VectorXf::Zero(kCond)),
      arm_proprio_(Eigen::VectorXf::Zero(kMotor)),
      gripper_proprio_(Eigen::VectorXf::Zero(kMotor)),
      visual_feature_map_(kFeature, static_cast<float>(params.alpha), static_cast<float>(params.beta), 0.0f, 1.0f),
      haptic_feature_map_(kFeature, static_cast<float>(params.alpha), static_cast<float>(params.beta), 0.0f, 1.0f),
      lateral_(neural::lateral_weights(kFeature, params.lateral_exc_radius, static_cast<float>(params.lateral_exc),
                                       params.lateral_inh_radius, static_cast<float>(params.lateral_inh))),
      cond_to_haptic_(Eigen::MatrixXf::Zero(kFeature, kCond)),
      v_input_(Eigen::VectorXf::Zero(kFeature)),
      h_input_(Eigen::VectorXf::Zero(kFeature)),
      noise_(Eigen::VectorXf::Zero(kFeature)),
      h_from_v_(kFeature, kFeature, params.reentry ? static_cast<float>(params.w0_reentry) : 0.0f),
      v_from_h_(kFeature, kFeature, params.reentry ? static_cast<float>(params.w0_reentry) : 0.0f),
      v_to_va2_inh_(kVA2Half, attn_units_, static_cast<float>(params.w0_attention)),
      v_to_va2_exc_(kVA2Half, attn_units_, static_cast<float>(params.w0_attention)),
      h_to_ha2_inh_(kHA2Half, attn_units_, static_cast<float>(params.w0_attention)),
      h_to_ha2_exc_(kHA2Half, attn_units_, static_cast<float>(params.w0_attention)),
      va2_(Eigen::VectorXf::Zero(2 * kVA2Half)),
      ha2_(Eigen::VectorXf::Zero(2 * kHA2Half)),
      va1_from_va2_(kVA1, 2 * kVA2Half),
      ha1_from_ha2_(kHA1, 2 * kHA2Half),
      ha1_from_skin_(Eigen::MatrixXf::Zero(kHA1, kSkin)),
      ha1_from_cond_(Eigen::MatrixXf::Zero(kHA1, kCond)),
      ha1_from_arm_(Eigen::MatrixXf::Zero(kHA1, kMotor)),
      va1_mod_(Eigen::VectorXf::Zero(kVA1)),
      ha1_mod_(Eigen::VectorXf::Zero(kHA1)),
      ha1_drive_(Eigen::VectorXf::Zero(kHA1)),
      va1_(Eigen::VectorXf::Zero(kVA1)),
      ha1_(Eigen::VectorXf::Zero(kHA1)),
      va1_focus_(Eigen::VectorXf::Zero(kVA1)),
      wheel_from_va1_(kMotor, kVA1),
      wheel_from_ha1_(Eigen::MatrixXf::Zero(kMotor, kHA1)),
      wheel_visual_(Eigen::VectorXf::Zero(kMotor)),
      wheel_haptic_(Eigen::VectorXf::Zero(kMotor)),
      wheel_map_(Eigen::VectorXf::Zero(kMotor)),
      arm_map_(Eigen::VectorXf::Zero(kMotor)),
      gripper_map_(Eigen::VectorXf::Zero(kMotor)),
      value_map_(Eigen::VectorXf::Zero(kValue)) {
  // normalisers: the summed activity of a code at full amplitude, mid-range
  Eigen::VectorXf tmp10(10), tmp100(kFeature);
  skin_code_.encode(0.55, 1.0, tmp10);
  skin_norm_ = tmp10.sum();
  level_code_.encode(0.5, 1.0, tmp10);
  level_norm_ = tmp10.sum();
  feature_code_.encode(0.5, 1.0, tmp100);
  cond_norm_ = tmp100.sum();

  // conductivity map -> haptic feature map: topographic (Gaussian over 1 unit, rows sum to 1)
  for (int i = 0; i < kFeature; ++i) {
    for (int j = 0; j < kCond; ++j) cond_to_haptic_(i, j) = static_cast<float>(std::exp(-0.5 * (i - j) * (i - j)));
    cond_to_haptic_.row(i) /= cond_to_haptic_.row(i).sum();
  }
  // VA2 -> VA1 and HA2 -> HA1: prewired, full; inhibitory population negative, excitatory positive
  va1_from_va2_.leftCols(kVA2Half).setConstant(static_cast<float>(-p_.va2_inh_gain / kVA2Half));
  va1_from_va2_.rightCols(kVA2Half).setConstant(static_cast<float>(p_.va2_exc_gain / kVA2Half));
  ha1_from_ha2_.leftCols(kHA2Half).setConstant(static_cast<float>(-p_.ha2_inh_gain / kHA2Half));
  ha1_from_ha2_.rightCols(kHA2Half).setConstant(static_cast<float>(p_.ha2_exc_gain / kHA2Half));
  // skin -> HA1 groups 0..7 (one group per skin site), each group sums to the site's pressure
  for (int s = 0; s < robot::kIrCount; ++s)
    for (int u = 0; u < 10; ++u) ha1_from_skin_(s * kGroup + u, s * 10 + u) = 1.0f / skin_norm_;
  // conductivity map -> HA1 gripper group: the group sums to the barrier level
  ha1_from_cond_.middleRows(kGripperGroup * kGroup, kGroup).setConstant(1.0f / (cond_norm_ * kGroup));
  // arm proprioceptors -> HA1 arm group: positive feedback of lowering ([H] 3.3)
  // only the proprioceptors of a lowered arm (preferred lowering above model.arm_feedback_onset)
  // project, so the loop has no drive at rest and latches once contact has brought the arm down;
  // the gripper, driven by this group, closes only when the arm is (nearly) down
  const double onset = p_.arm_feedback_onset;
  for (int u = 0; u < kMotor; ++u)
    ha1_from_arm_(kArmGroup * kGroup + u, u) =
        static_cast<float>(std::clamp((level_code_.preferred(u) - onset) / (1 - onset), 0.0, 1.0)) / level_norm_;
  // wheel motor map: 10 units with preferred headings -162 .. 162 deg; VA1 cells and HA1 skin
  // groups project by the Gaussian of the angle difference (sd = the 36 deg unit spacing)
  const double spacing = 2 * kPi / kMotor;
  auto tuning = [&](double a, int u) {
    const double d = wrap(a - (-kPi + spacing * (u + 0.5)));
    return std::exp(-0.5 * d * d / (spacing * spacing));
  };
  for (int u = 0; u < kMotor; ++u) {
    const double th = -kPi + spacing * (u + 0.5);
    wheel_sin_[u] = std::sin(th), wheel_cos_[u] = std::cos(th);
    for (int k = 0; k < kVA1; ++k) wheel_from_va1_(u, k) = static_cast<float>(tuning(cell_azimuth(k), u));
    for (int s = 0; s < robot::kIrCount; ++s)
      for (int q = 0; q < kGroup; ++q) wheel_from_ha1_(u, s * kGroup + q) = static_cast<float>(tuning(kSkinSite[s], u));
  }
  // DEVIATION [H] 3.2 (model.skin_eye_gain; DEVIATION 10 in docs): the front IR proximity pulls the eye
  // onto near cells at the sensor's azimuth, so the fovea codes the object the skin reports, not
  // another one in view (docs/model-reentrant.md, "Binding the eye to the touched object"); the
  // pull of sensor s on cell k: Gaussian of the azimuth difference x near (low in the image)
  for (int s = 0; s < 4; ++s)  // the sensors inside the 90 degree lens: 1-4
    for (int k = 0; k < kVA1; ++k) {
      const double d = cell_azimuth(k) - kSkinSite[s + 1], w = params.skin_eye_width * kDeg;
      const double near = std::clamp((vision::cell_centre(k)[1] - params.horizon_row) / params.near_rows, 0.0, 1.0);
      skin_eye_[s][k] = static_cast<float>(std::exp(-d * d / (2 * w * w)) * near);
    }
  wheel_norm_ = 0;
  for (int u = 0; u < kMotor; ++u) wheel_norm_ += tuning(0.0, u) * wheel_cos_[u];
  // wander: Ornstein-Uhlenbeck, exact discretisation
  wander_decay_ = std::exp(-p_.step / p_.wander_tau);
  wander_kick_ = p_.wander_sd * std::sqrt(1 - wander_decay_ * wander_decay_);
  fill_probe();
}

// ---- sensory maps -------------------------------------------------------------------------
void ReentrantModel::sense(const robot::Observation& obs) {
  // periphery -> bright-spot operator -> VA1 sensory drive
  vision::periphery_average(obs.camera, periphery_);
  vision::bright_spot(periphery_, p_.bright_surround, p_.bright_threshold, bright_);
  for (int k = 0; k < kVA1; ++k) spot_drive_(k) = clamp01(bright_[k] / p_.bright_ref);
  // fovea at the current eye position -> edge energy -> coded texture
  vision::extract_fovea(obs.camera, obs.eye, fovea_);
  for (int r = 0; r < vision::kFovea; ++r)
    for (int c = 0; c < vision::kFovea; ++c)
      fovea_units_(r * vision::kFovea + c) = fovea_[(r + 1) * vision::kFoveaPadded + c + 1] / 255.0f;
  int interior = 0;
  const double energy = vision::interior_edge_energy(fovea_, p_.object_level, interior);
  texture_ = clamp01((energy - p_.texture_floor) / (p_.texture_ref - p_.texture_floor));
  // the feature map sees the fovea only while it rests on a spot (gate = strongest spot drive
  // in the 3x3 cells around the foveated one); a fovea on empty floor drives nothing
  const int eye_cell = vision::cell_of_pixel(vision::clamp_eye(obs.eye));
  const int ex = eye_cell % vision::kPeripheryW, ey = eye_cell / vision::kPeripheryW;
  float gate = 0;
  for (int y = std::max(0, ey - 1); y <= std::min(vision::kPeripheryH - 1, ey + 1); ++y)
    for (int x = std::max(0, ex - 1); x <= std::min(vision::kPeripheryW - 1, ex + 1); ++x)
      gate = std::max(gate, spot_drive_(y * vision::kPeripheryW + x));
  // ... and only as far as the fovea holds object surface to judge
  fovea_gate_ = std::min(gate, clamp01(static_cast<double>(interior) / p_.fovea_min_pixels));
  feature_code_.encode(texture_, fovea_gate_, texture_code_);
  // skin: 10 units per IR sensor, amplitude = pressure above threshold
  for (int s = 0; s < robot::kIrCount; ++s) {
    const double ir = obs.ir[s] / 1023.0;
    const double pressure = ir > p_.skin_threshold ? (ir - p_.skin_threshold) / (1 - p_.skin_threshold) : 0.0;
    skin_code_.encode(pressure, pressure, skin_.segment(s * 10, 10));
  }
  // conductivity map: population code of the reading, present only while the fingers hold
  // something (barrier on, gripper closed): the sensor reads through the fingers' contact
  const double barrier = obs.barrier / 255.0;
  const double held = barrier * std::clamp((obs.gripper / 255.0 - p_.grip_hold_level) / 0.1 + 1.0, 0.0, 1.0);
  feature_code_.encode(obs.conductivity / 255.0, held, conductivity_map_);
  // proprioceptors
  const double lowering = std::clamp((obs.arm - p_.arm_up) / (p_.arm_down - p_.arm_up), 0.0, 1.0);
  level_code_.encode(lowering, 1.0, arm_proprio_);
  level_code_.encode(std::clamp(obs.gripper / 255.0, 0.0, 1.0), 1.0, gripper_proprio_);
}

// ---- feature maps: [H] Eq. 2 ------------------------------------------------------------------
void ReentrantModel::update_feature_maps() {
  const Eigen::VectorXf& av = visual_feature_map_.activity();
  const Eigen::VectorXf& ah = haptic_feature_map_.activity();
  // visual: sensory (fovea texture code) + lateral + reentrant from H
  v_input_ = texture_code_;
  v_input_.noalias() += lateral_ * av;
  if (p_.reentry) v_from_h_.accumulate(ah, v_input_);
  // haptic: sensory (conductivity map) + lateral + reentrant from V
  h_input_.noalias() = cond_to_haptic_ * conductivity_map_;
  h_input_.noalias() += lateral_ * ah;
  if (p_.reentry) h_from_v_.accumulate(av, h_input_);
  if (p_.noise > 0) {
    for (int i = 0; i < kFeature; ++i) noise_(i) = static_cast<float>(rng_.normal(0, p_.noise));
    v_input_ += noise_;
    for (int i = 0; i < kFeature; ++i) noise_(i) = static_cast<float>(rng_.normal(0, p_.noise));
    h_input_ += noise_;
  }
  visual_feature_map_.step(v_input_);  // [H] Eq. 2
  haptic_feature_map_.step(h_input_);  // [H] Eq. 2
}

// ---- attention maps: [H] Eq. 1 ----------------------------------------------------------------
void ReentrantModel::update_attention() {
  const Eigen::VectorXf& av = visual_feature_map_.activity();
  const Eigen::VectorXf& ah = haptic_feature_map_.activity();
  // VA2 / HA2: weighted sums of feature-map activity; topography prewired (areas 1..n onto the
  // inhibitory population, 11-n..10 onto the excitatory one, n = model.attention_areas; the middle
  // areas, half-textured views such as a lifted striped peg partly out of view, project nowhere),
  // strengths learned
  v_to_va2_inh_.propagate(av.head(attn_units_), va2_.head(kVA2Half));  // [H] Eq. 1
  v_to_va2_exc_.propagate(av.tail(attn_units_), va2_.tail(kVA2Half));  // [H] Eq. 1
  h_to_ha2_inh_.propagate(ah.head(attn_units_), ha2_.head(kHA2Half));  // [H] Eq. 1
  h_to_ha2_exc_.propagate(ah.tail(attn_units_), ha2_.tail(kHA2Half));  // [H] Eq. 1
  // VA1 / HA1: sensory drive (Eq. 1 sensory term) times (tonic gain + VA2/HA2 term)
  // DEVIATION [H] Eq. 1: the VA2 -> VA1 and HA2 -> HA1 terms act multiplicatively on the
  // sensory drive. VA2/HA2 carry no location, so an additive term would shift every VA1 unit
  // alike and could neither move the location of activity nor "suppress" a spot; as a gain
  // they suppress (and, past -1, invert: the robot turns away) or enhance the attended spot.
  // empty-grasp inhibition (walls, missed objects): see act(); it breaks both loops
  const float empty = static_cast<float>(p_.frustration_gain * std::max(0.0, frustration_ - p_.frustration_threshold));
  va1_mod_.noalias() = va1_from_va2_ * va2_;
  // (the empty-grasp term only silences VA1, it never inverts it: the haptic loop steers the
  // escape; an inverted VA1 could turn the robot back into the wall)
  const float silence = std::max(0.0f, 1.0f - empty);
  va1_ = spot_drive_.cwiseProduct(((va1_mod_.array() + static_cast<float>(p_.va1_gain)) * silence).matrix());
  ha1_drive_.noalias() = ha1_from_skin_ * skin_;
  ha1_drive_.noalias() += ha1_from_cond_ * conductivity_map_;
  ha1_drive_.noalias() += ha1_from_arm_ * arm_proprio_;
  ha1_mod_.noalias() = ha1_from_ha2_ * ha2_;
  ha1_ = ha1_drive_.cwiseProduct((ha1_mod_.array() + static_cast<float>(p_.ha1_gain) - empty).matrix());
}

// ---- motor maps and command -----------------------------------------------------------------
robot::Command ReentrantModel::act(const robot::Observation& obs) {
  robot::Command cmd;
  // eye muscles: saccade onto the strongest |VA1| cell (refined to the brightness centroid)
  // (cells inside the previous focus of attention count 1 + attention_persistence times: the
  // eye stays on a spot instead of hopping between spots of similar strength)
  int best = -1;
  float best_abs = static_cast<float>(p_.eye_threshold);
  const int prev = attended_cell_, r = p_.focus_radius;
  // DEVIATION [H] 3.2 (model.eye_hold; DEVIATION 11 in docs): while the arm is down exploring (HA1
  // arm group past 0.5) the eye makes no saccade and stays on the attended object, as the body holds
  // still; otherwise a learned suppression of the held object sends it to another one, and learning
  // pairs the touch with what that one looks like (crossed reentrant weights)
  const double arm_group = ha1_.segment(kArmGroup * kGroup, kGroup).sum();
  const bool eye_held = p_.eye_hold && prev >= 0 && arm_group > 0.5;
  for (int k = 0; k < kVA1 && !eye_held; ++k) {
    float a = std::fabs(va1_(k));
    if (p_.skin_eye_gain > 0) {  // the skin's pull on the eye (DEVIATION, see the constructor)
      double pull = 0;
      for (int s = 0; s < 4; ++s) pull = std::max(pull, obs.ir[s + 1] / 1023.0 * skin_eye_[s][k]);
      a *= static_cast<float>(1 + p_.skin_eye_gain * pull);
    }
    if (prev >= 0 && std::abs(k % vision::kPeripheryW - prev % vision::kPeripheryW) <= r &&
        std::abs(k / vision::kPeripheryW - prev / vision::kPeripheryW) <= r)
      a *= static_cast<float>(1 + p_.attention_persistence);
    if (a > best_abs) best_abs = a, best = k;
  }
  if (eye_held) best = prev;
  attended_cell_ = best;
  va1_focus_.setZero();
  if (best >= 0) {
    const auto c = vision::cell_centre(best);
    cmd.eye = vision::clamp_eye(vision::bright_centroid(obs.camera, c[0], c[1], p_.eye_window));
    const int bx = best % vision::kPeripheryW, by = best / vision::kPeripheryW;
    for (int y = std::max(0, by - r); y <= std::min(vision::kPeripheryH - 1, by + r); ++y)
      for (int x = std::max(0, bx - r); x <= std::min(vision::kPeripheryW - 1, bx + r); ++x)
        va1_focus_(y * vision::kPeripheryW + x) = va1_(y * vision::kPeripheryW + x);
  } else {
    cmd.eye = {robot::kCameraWidth / 2, robot::kCameraHeight / 2};
  }
  // wheel motor map: location of activity -> rotation (sin) and translation (cos)
  wheel_visual_.noalias() = wheel_from_va1_ * va1_focus_;
  wheel_haptic_.noalias() = wheel_from_ha1_ * ha1_;
  wheel_map_ = wheel_visual_ + wheel_haptic_;
  double yv = 0, xv = 0, yh = 0, xh = 0;
  for (int u = 0; u < kMotor; ++u) {
    yv += wheel_visual_(u) * wheel_sin_[u], xv += wheel_visual_(u) * wheel_cos_[u];
    yh += wheel_haptic_(u) * wheel_sin_[u], xh += wheel_haptic_(u) * wheel_cos_[u];
  }
  yv /= wheel_norm_, xv /= wheel_norm_, yh /= wheel_norm_, xh /= wheel_norm_;
  // HA1 group sums: front contact, gripper (barrier), arm (lowering)
  // front = HA1 activity of the centre skin groups: what the arm motor map sees
  double front = 0;
  for (int s = 0; s < robot::kIrCount; ++s) front += front_weight(kSkinSite[s]) * ha1_.segment(s * kGroup, kGroup).sum();
  const double grip_group = ha1_.segment(kGripperGroup * kGroup, kGroup).sum();
  const double barrier = obs.barrier / 255.0;
  // holding: barrier on and the gripper closed to the hold level (ramp over the last 0.1)
  const double holding = barrier * std::clamp((obs.gripper / 255.0 - p_.grip_hold_level) / 0.1 + 1.0, 0.0, 1.0);

  // empty-grasp integrator: skin contact on the front half or a lowered arm with nothing between the
  // fingers (a wall, a missed object) builds up inhibition of HA1 (the loop breaks: arm up,
  // gripper open, back off); it decays once the skin is silent and the arm is up again
  double front_skin = 0;
  for (int s = 0; s < robot::kIrCount; ++s)
    front_skin += front_weight(kSkinSite[s]) * skin_.segment(s * 10, 10).sum() / skin_norm_;
  // DEVIATION [H] (empty grasp, DEVIATION 4 in docs/model-reentrant.md): the integrator's input is
  // what the arm-gripper's own proprioceptors report as a grasp that cannot succeed, while the
  // barrier sees nothing: the gripper closure (0 open .. 1 at the level where the fingers stop on
  // a peg: the fingers closed on nothing, e.g. a missed object), or the arm stalled short of the
  // lowering the front skin contact calls for (arm_gain x front pressure, taken before any
  // inhibition: a wall, or a peg pressed against the body, blocks it or even pushes it back behind
  // its raised position). It used to be min(1, front skin + arm lowering) x (1 - barrier), which
  // also integrated the ~2-3 s of every normal approach (measured 0.3..0.45 at the grasp, threshold
  // 0.4) and the residue of earlier contacts (time constant 5 s): it broke ~40 % of all grasps
  // before any learning (harness encounters, model.eta = 0).
  const double arm_pos = (obs.arm - p_.arm_up) / (p_.arm_down - p_.arm_up);  // unclamped lowering
  // (closure counts only with the arm lowered, and not while the barrier's recent trace is on: a
  // gripper whose object was just taken out of it, as the harness does with collected objects,
  // made no empty grasp; the trace decays like a feature-map unit, model.beta per step)
  barrier_trace_ = std::max(barrier, p_.beta * barrier_trace_);
  const double closure = std::clamp(obs.gripper / 255.0 / p_.grip_hold_level, 0.0, 1.0) *
                         std::clamp(arm_pos, 0.0, 1.0) * (1 - barrier_trace_);
  // stalled: the arm moved less than 1 % of its span in the last step (not on its way down)
  const double stalled = std::clamp(1.0 - std::fabs(arm_pos - last_arm_pos_) / 0.01, 0.0, 1.0);
  last_arm_pos_ = arm_pos;
  // demand: the larger of the skin's call and the arm's own last command (efference copy); the
  // shortfall counts as a fraction of the demand (an arm stalled half-way is as blocked as one
  // stalled at the top)
  const double demand = std::max(arm_command_level_, std::min(1.0, p_.arm_gain * front_skin));
  // (or displaced beyond its own command: measured in a corner, the arm pressed to raw 255 while
  // commanded to ~165)
  const double arm_blocked =
      std::clamp(std::max(demand - arm_pos, arm_pos - arm_command_level_) / std::max(demand, 0.25), 0.0, 1.0) * stalled;
  // the fingers likewise: stalled short of their own last closing command with the arm down (a
  // wall or a corner between them; on a held peg the barrier is on and nothing counts)
  const double grip_pos = std::clamp(obs.gripper / 255.0, 0.0, 1.0);
  const double grip_stalled = std::clamp(1.0 - std::fabs(grip_pos - last_grip_pos_) / 0.01, 0.0, 1.0);
  last_grip_pos_ = grip_pos;
  const double grip_blocked = std::clamp((grip_command_level_ - grip_pos) / std::max(grip_command_level_, 0.25), 0.0, 1.0) *
                              grip_stalled * std::clamp(arm_pos, 0.0, 1.0);
  // (a stalled arm counts even with something between the fingers: a held object the arm cannot
  // lift, e.g. jammed against a wall, is let go; closure and stalled fingers need an empty barrier)
  frustration_ = p_.frustration_beta * frustration_ +
                 p_.frustration_alpha * std::max(arm_blocked, std::max(closure, grip_blocked) * (1 - barrier));
  wander_ = wander_decay_ * wander_ + wander_kick_ * rng_.normal();

  // with the arm down (exploring) the body holds still: the positive wheel drives are gated by
  // 1 - (HA1 arm group), which is silent until the arm is past model.arm_feedback_onset
  // (backing off under inhibition is not gated)
  const double hold_still = 1 - std::clamp(arm_group, 0.0, 1.0);
  const double omega = (p_.k_rot_visual * std::tanh(yv) + p_.k_rot_haptic * std::tanh(yh) + wander_) * hold_still;
  const double brake = std::clamp(1 - p_.brake_gain * front_skin - barrier, 0.0, 1.0);
  // translation from the location of attended activity: an attended spot replaces the default
  // drive; high in the image (far) it is approached fast, low in the image (near) slowly
  const double attended = std::min(1.0, std::fabs(xv));
  const double far = best >= 0 ? std::clamp(1 - (cmd.eye[1] - p_.horizon_row) / p_.near_rows, 0.0, 1.0) : 1.0;
  // (an inverted, i.e. inhibited, spot turns the robot away but does not drive it backwards)
  const double v_visual = std::max(0.0, std::tanh(xv)) * (p_.v_creep + p_.v_approach * far);
  const double v = (p_.v_explore * (1 - attended) + v_visual) * brake * hold_still + p_.v_back * std::min(0.0, std::tanh(xh));
  // DEVIATION [H] (held-inhibition turn, model.held_turn_after; off by default): an empty-grasp
  // inhibition held this long turns the robot on the spot, in its wander's direction (~170 deg at
  // the defaults: it then faces away from what held it)
  held_steps_ = frustration_ > p_.frustration_threshold ? held_steps_ + 1 : 0;
  if (p_.held_turn_after > 0 && turn_steps_ == 0 && held_steps_ * p_.step >= p_.held_turn_after) {
    turn_steps_ = std::lround(p_.held_turn_time / p_.step);
    turn_sign_ = wander_ >= 0 ? 1 : -1;
    held_steps_ = 0;
  }
  const bool turning = turn_steps_ > 0;
  if (turning) --turn_steps_;
  for (int w = 0; w < 2; ++w) {
    const double side = w == 0 ? -1 : 1;  // left wheel slower for a left (positive) turn
    const double speed = turning ? side * turn_sign_ * p_.held_turn_rate * p_.wheel_base / 2
                                 : v + side * omega * p_.wheel_base / 2;
    cmd.wheel_speed[w] = std::clamp(speed, -p_.v_max, p_.v_max);
  }
  // arm motor map: lowering drive from the front contact and the arm's own feedback; holding
  // (barrier + closed gripper) cancels it: the arm lifts what it grasped
  // (the lift waits until the haptic feature map has responded to what is held: exploration
  // lasts until the object is "felt", about one feature-map time constant)
  // DEVIATION [H] (lift after "felt", DEVIATION 7): the lift starts only once the map's peak has
  // reached model.felt_level and is complete at full activity (it used to ramp from 0, so the arm
  // began lifting the moment anything was felt and an exploration gave learning only ~0.5 s)
  const double felt =
      std::clamp((haptic_feature_map_.activity().maxCoeff() - p_.felt_level) / (1.0 - p_.felt_level), 0.0, 1.0);
  // [H] 1: "once it has visually focused an object the robot starts exploring it" (model.focus_memory,
  // 0 = off): the front skin's lowering drive is gated by a trace of the attended VA1
  // activity at a near spot (low in the image: 1 - far); a spot that learning keeps suppressed below
  // focus_floor does not count, so the arm stays up and the loop breaks
  double focus = 1;
  if (p_.focus_memory > 0) {
    const double seen = best >= 0 ? std::clamp((va1_(best) - p_.focus_floor) / (p_.focus_ref - p_.focus_floor), 0.0, 1.0) * (1 - far) : 0.0;
    focus = focus_trace_ = std::max(seen, p_.focus_memory * focus_trace_);
  }
  const double arm_drive = p_.arm_gain * (front * focus + arm_group) * (1 - p_.lift_gain * holding * felt);
  level_code_.encode(clamp01(arm_drive), 1.0, arm_map_);
  const double arm_level = std::clamp(level_code_.decode(arm_map_, 0.0), 0.0, 1.0);
  cmd.arm = p_.arm_up + arm_level * (p_.arm_down - p_.arm_up);
  arm_command_level_ = arm_level;
  // gripper motor map: closing drive from the lowered arm and from what is between the fingers
  // (what is between the fingers counts once the arm is down or the object is held, so the
  // fingers close on the object only at the bottom and stay closed while the arm lifts it)
  const double grip_drive = p_.grip_gain * (arm_group + grip_group * std::max(std::clamp(arm_group, 0.0, 1.0), holding));
  level_code_.encode(clamp01(grip_drive), 1.0, gripper_map_);
  const double grip_level = std::clamp(level_code_.decode(gripper_map_, 0.0), 0.0, 1.0);
  cmd.gripper = 255.0 * grip_level;
  grip_command_level_ = grip_level;

  // value map: units 0..9 holding (barrier x gripper proprioception), 10..19 conductivity
  const double cond = obs.conductivity / 255.0;
  value_map_.head(kValue / 2).setConstant(clamp01(p_.value_hold_gain * holding));
  value_map_.tail(kValue / 2).setConstant(clamp01(p_.value_cond_gain * barrier * cond));
  value_ = p_.value_gating ? value_map_.mean() : 1.0f;

  probe_.ha1_front = front;
  probe_.arm_drive = arm_level;
  probe_.grip_drive = grip_level;
  probe_.va1_peak = best >= 0 ? va1_(best) : 0.0;
  return cmd;
}

// ---- learning: [H] Eq. 3 ------------------------------------------------------------------------
void ReentrantModel::learn() {
  const float v = value_, eta = static_cast<float>(p_.eta), eps = static_cast<float>(p_.epsilon);
  if (v == 0.0f || (eta == 0.0f && eps == 0.0f)) return;
  const Eigen::VectorXf& av = visual_feature_map_.activity();
  const Eigen::VectorXf& ah = haptic_feature_map_.activity();
  if (p_.reentry) {
    h_from_v_.learn(v, eta, eps, ah, av);  // [H] Eq. 3, post H, pre V
    v_from_h_.learn(v, eta, eps, av, ah);  // [H] Eq. 3, post V, pre H
  }
  v_to_va2_inh_.learn(v, eta, eps, va2_.head(kVA2Half), av.head(attn_units_));  // [H] Eq. 3
  v_to_va2_exc_.learn(v, eta, eps, va2_.tail(kVA2Half), av.tail(attn_units_));  // [H] Eq. 3
  h_to_ha2_inh_.learn(v, eta, eps, ha2_.head(kHA2Half), ah.head(attn_units_));  // [H] Eq. 3
  h_to_ha2_exc_.learn(v, eta, eps, ha2_.tail(kHA2Half), ah.tail(attn_units_));  // [H] Eq. 3
}

robot::Command ReentrantModel::step(const robot::Observation& obs) {
  sense(obs);
  update_feature_maps();
  update_attention();
  const robot::Command cmd = act(obs);
  learn();
  fill_probe();
  return cmd;
}

void ReentrantModel::fill_probe() {
  const Eigen::VectorXf& av = visual_feature_map_.activity();
  const Eigen::VectorXf& ah = haptic_feature_map_.activity();
  constexpr int a1 = 0, a9 = 8 * kArea;  // first unit of area 1 and of area 9
  probe_.v1 = av.segment(a1, kArea).mean(), probe_.v9 = av.segment(a9, kArea).mean();
  probe_.h1 = ah.segment(a1, kArea).mean(), probe_.h9 = ah.segment(a9, kArea).mean();
  probe_.va2_inh = va2_.head(kVA2Half).mean(), probe_.va2_exc = va2_.tail(kVA2Half).mean();
  probe_.ha2_inh = ha2_.head(kHA2Half).mean(), probe_.ha2_exc = ha2_.tail(kHA2Half).mean();
  probe_.value = value_;
  // XY = mean weight onto area X from area Y
  probe_.V1H1 = v_from_h_.mean_block(a1, kArea, a1, kArea);
  probe_.V9H9 = v_from_h_.mean_block(a9, kArea, a9, kArea);
  probe_.V1H9 = v_from_h_.mean_block(a1, kArea, a9, kArea);
  probe_.V9H1 = v_from_h_.mean_block(a9, kArea, a1, kArea);
  probe_.H1V1 = h_from_v_.mean_block(a1, kArea, a1, kArea);
  probe_.H9V9 = h_from_v_.mean_block(a9, kArea, a9, kArea);
  probe_.H1V9 = h_from_v_.mean_block(a1, kArea, a9, kArea);
  probe_.H9V1 = h_from_v_.mean_block(a9, kArea, a1, kArea);
  // area 1 is column block 0 of the inhibitory projections; area 9 is block n - 2 of the excitatory ones
  probe_.V1_VA2inh = v_to_va2_inh_.mean_block(0, kVA2Half, a1, kArea);
  probe_.V9_VA2exc = v_to_va2_exc_.mean_block(0, kVA2Half, a9 - (kFeature - attn_units_), kArea);
  probe_.H1_HA2inh = h_to_ha2_inh_.mean_block(0, kHA2Half, a1, kArea);
  probe_.H9_HA2exc = h_to_ha2_exc_.mean_block(0, kHA2Half, a9 - (kFeature - attn_units_), kArea);
  probe_.texture = texture_;
  probe_.fovea_gate = fovea_gate_;
  probe_.frustration = frustration_;
}

std::size_t ReentrantModel::unit_count() const {
  return static_cast<std::size_t>(fovea_units_.size() + spot_drive_.size()  // fovea 400, periphery 300
                                  + va1_.size() + va2_.size()                // VA1 300, VA2 300
                                  + visual_feature_map_.size()               // V 100
                                  + skin_.size() + conductivity_map_.size()  // skin 80, conductivity 100
                                  + ha1_.size() + ha2_.size()                // HA1 100, HA2 100
                                  + haptic_feature_map_.size()               // H 100
                                  + wheel_map_.size() + arm_map_.size() + gripper_map_.size()  // motor 30
                                  + arm_proprio_.size() + gripper_proprio_.size()              // proprio 20
                                  + value_map_.size());                                        // value 20
}

std::size_t ReentrantModel::connection_count() const {
  using neural::nonzero_count;
  // fixed operators: bright-spot centre-surround taps per periphery cell, Sobel taps per fovea pixel
  const int r = p_.bright_surround;
  std::size_t bright_taps = 0;
  for (int y = 0; y < vision::kPeripheryH; ++y)
    for (int x = 0; x < vision::kPeripheryW; ++x)
      bright_taps += static_cast<std::size_t>((std::min(vision::kPeripheryH - 1, y + r) - std::max(0, y - r) + 1) *
                                              (std::min(vision::kPeripheryW - 1, x + r) - std::max(0, x - r) + 1));
  const std::size_t sobel_taps = 400 * 12;  // two 3x3 kernels with 6 nonzero taps each
  const std::size_t texture_code = 100;     // edge energy -> one input per V unit
  std::size_t n = bright_taps + sobel_taps + texture_code;
  n += 2 * nonzero_count(lateral_) + nonzero_count(cond_to_haptic_);
  n += (p_.reentry ? h_from_v_.connection_count() + v_from_h_.connection_count() : 0);
  n += v_to_va2_inh_.connection_count() + v_to_va2_exc_.connection_count();
  n += h_to_ha2_inh_.connection_count() + h_to_ha2_exc_.connection_count();
  n += nonzero_count(va1_from_va2_) + nonzero_count(ha1_from_ha2_);
  n += nonzero_count(ha1_from_skin_) + nonzero_count(ha1_from_cond_) + nonzero_count(ha1_from_arm_);
  n += nonzero_count(wheel_from_va1_) + nonzero_count(wheel_from_ha1_);
  n += static_cast<std::size_t>(kVA1);           // VA1 -> eye muscles (peak location)
  n += 2 * 1 * kHA1 + 2 * kMotor * kMotor / 10;  // HA1 group sums -> arm, gripper maps; maps -> decoders
  n += static_cast<std::size_t>(kValue) * (kMotor + 1 + 1);  // value map <- gripper proprio, barrier, conductivity
  return n;
}

}  // namespace categorize::reentrant
