// src/models/smm/smm_model.h: the [S] controller. Extended Braitenberg Architecture with a
// Sensory-Motor Map (Scheier & Lambrinos, AI Lab TR 95.12). Sees only robot::Observation,
// returns robot::Command. See docs/model-smm.md for every equation and choice.
//
// Each step (0.1 s):
//   x_i = ir_i/1023; contact traces c_L, c_R (turn towards object)
//   in(t) = (ir_0..7 / ir_scale, mean omega(t-1..t-10) / omega_scale)     input of the SMM
//           (smm_omega_average false: the 10 values, as in [S])
//   a_i(t) = beta a_i(t-1) + exp(-1/2 ||w_i - in(t)||^2)                  [S] Eq. 3
//   G = c sum_j w_j a_j / sum_j a_j,  A = c sum_j u_j a_j / sum_j a_j         learned associations
//   Q  += dt (bias_rate u_turn + k_Q (G - k_c A) - k_LQ L - Q/tau_Q)         grasp quantity
//   L  += dt ((k_fail max(F, miss) + k_L max(0, A - k_c G))(1 - L) - L/tau_L) avoid drive
//   dw_j = v (eta Q a_j - epsilon (Q + a_j) w_j)                           [S] Eq. 4, v = weight
//   du_j = F (eta L a_j - epsilon (L + a_j) u_j)                           [S] Eq. 4, F = failed lift
//   s = sum_i o_i  (forward, avoid, leave, turn, nest, grasp)              [S] Eq. 1
//   omega(t) = s_l - s_r                                                    [S] Eq. 2
#pragma once
#include "core/random.h"
#include "models/smm/processes.h"
#include "models/smm/sensory_motor_map.h"
#include "models/smm/smm_params.h"
#include "robot/interface.h"

#include <Eigen/Core>
#include <cstdint>

namespace categorize::smm {

// Phase of the grasp movement (a sensor-driven reflex chain inside the grasp process).
enum class GraspPhase : int { free = 0, orient, lower, creep, close, lift, carry, deposit, release };

// Logged by the harness each step (no ground truth in here).
struct Probe {
  double q = 0;                       // grasp quantity Q
  double value = 0;                   // value signal v(t) (weight sensor)
  int winner = 0;                     // SMM best-matching unit (largest leaky activation)
  bool grasping = false;              // executing a grasp attempt: arm lowering, creeping, gripper closing, lifting
  bool circling = false;              // turn towards object active (contact trace > 1/2, no grasp movement)
  int direction = 0;                  // +1 = object on the left, -1 = on the right, 0 = none
  const float* activation = nullptr;  // current SMM activation (units values), [S] Eq. 3
  int units = 0;
  // extras
  double avoid_drive = 0;             // L
  double fail_value = 0;              // value of a failed lift F(t) for the avoid association
  double grasp_drive = 0;             // g = logistic((Q - threshold)/width)
  double grasp_assoc = 0;             // G: grasp association of the current map activity (times the contact)
  double avoid_assoc = 0;             // A: avoid association of the current map activity (times the contact)
  int phase = 0;                      // GraspPhase
  const float* normalized = nullptr;  // (1 - beta) a, in [0, 1]
  double contact = 0;                 // contact trace of turn towards object (the larger side)
  double map_gate = 0;                // gain of the Kohonen update and of the circling trace this step
};

// Output of each process onto the speed quantities in the last step ([S] Eq. 1 terms).
struct ProcessOutputs {
  Wheels forward, avoid, leave, turn, nest, grasp;
  Wheels sum() const {
    Wheels s = forward;
    s += avoid;
    s += leave;
    s += turn;
    s += nest;
    s += grasp;
    return s;
  }
};

class SmmModel {
 public:
  SmmModel(const SmmParams& p, std::uint64_t seed);

  robot::Command step(const robot::Observation& obs);  // one control step; allocates nothing
  const Probe& probe() const { return probe_; }
  void set_learning(bool on) { learning_ = on; }
  bool learning() const { return learning_; }

  // introspection for tests, figures and the harness
  const ProcessOutputs& outputs() const { return outputs_; }
  const SensoryMotorMap& map() const { return map_; }
  SensoryMotorMap& mutable_map() { return map_; }
  const Eigen::VectorXf& grasp_weights() const { return w_grasp_; }  // (units) w_j: SMM -> Q
  const Eigen::VectorXf& avoid_weights() const { return w_avoid_; }  // (units) u_j: SMM -> L
  Eigen::VectorXf& mutable_grasp_weights() { return w_grasp_; }
  Eigen::VectorXf& mutable_avoid_weights() { return w_avoid_; }
  const Eigen::VectorXf& input() const { return input_; }           // (8 + 1 or 8 + history)
  const Eigen::VectorXf& circling_trace() const { return trace_; }  // (units)
  const SmmParams& params() const { return p_; }
  GraspPhase phase() const { return phase_; }

 private:
  void grasp_program(const robot::Observation& obs, const Proximity& x, double value);
  void begin(GraspPhase ph) {
    phase_ = ph;
    phase_steps_ = 0;
  }

  SmmParams p_;
  bool learning_ = true;
  SensoryMotorMap map_;
  Eigen::VectorXf input_;    // (8 + 1 or 8 + history), scaled SMM input
  Eigen::VectorXf omega_;    // (history), omega(t-1), omega(t-2), ...  m/s
  Eigen::VectorXf trace_;    // (units), SMM activation held from circling
  Eigen::VectorXf w_grasp_;  // (units), SMM -> Q
  Eigen::VectorXf w_avoid_;  // (units), SMM -> L

  // internal quantities
  double contact_left_ = 0, contact_right_ = 0;
  double turn_persistence_ = 0;  // m/s, low-passed signed turn output of turn towards object
  double q_ = 0;                 // grasp quantity
  double avoid_drive_ = 0;       // L
  double stall_forward_ = 0;     // m/s, low-passed mean wheel command (stall detector)
  double stall_omega_ = 0;       // m/s, low-passed omega command
  double stall_front_ = 0;       // low-passed max(x2, x3)
  double stall_side_ = 0;        // low-passed (right - left) proximity, picks the escape direction
  int stall_count_ = 0;          // steps stalled
  int escape_left_ = 0;          // steps of escape turn still to run
  int since_escape_ = 1 << 20;   // steps since the last escape turn ended (stall_escape_growth)
  int escape_length_ = 0;        // steps of the last escape turn
  double escape_dir_ = 0;        // +1 = turn left
  double fail_value_ = 0;        // F, value of a failed lift (event with memory)
  double value_ = 0;             // v, weight value system (with memory)
  GraspPhase phase_ = GraspPhase::free;
  int phase_steps_ = 0;
  int side_ = 0;  // +1 left, -1 right: where the object was when the movement began
  bool barrier_seen_ = false;
  int arm_stuck_steps_ = 0;
  bool failed_ = false;     // the current release follows a failed lift
  bool delivered_ = false;  // the current release follows a lift (peg taken or put down)
  double missed_ = 0;       // the current release follows a miss (nothing in the fingers)
  double arm_target_ = 0, gripper_target_ = 0;
  double lifted_ = 0;  // bring-to-nest activity from the value signal

  ProcessOutputs outputs_;
  Probe probe_;
};

}  // namespace categorize::smm
