// src/models/smm/sensory_motor_map.h: the Sensory-Motor Map of [S]: a Kohonen self-organizing
// map on a rows x cols grid whose units have the leaky-integrator activation of [S] Eq. 3.
//
//   a_i(t) = beta a_i(t-1) + exp(-1/2 ||w_i - in(t)||^2)            [S] Eq. 3
//   winner c = argmax_i a_i(t)                                       (temporal Kohonen map)
//   w_i += alpha(k) h_ci(k) (in(t) - w_i),  h_ci = exp(-d_grid(c,i)^2 / (2 sigma(k)^2))
//   alpha(k) = alpha_f + (alpha_0 - alpha_f) exp(-k/K), sigma(k) likewise   (standard Kohonen)
//
// k counts learning steps (gain-weighted). a_i converges to exp(..)/(1 - beta) for a constant
// input; normalized() gives (1 - beta) a_i in [0, 1]. Nothing allocates after construction.
#pragma once
#include "core/random.h"

#include <Eigen/Core>

namespace categorize::smm {

struct SomParams {
  int rows = 10, cols = 10, dim = 18;
  float beta = 0.8f;  // [S] Eq. 3
  float rate = 0.1f, rate_final = 0.01f;
  float radius = 3.0f, radius_final = 0.7f;
  float decay_steps = 2000.0f;
};

class SensoryMotorMap {
 public:
  // Weights drawn uniformly in [lo_d, hi_d] per input dimension d.
  SensoryMotorMap(const SomParams& p, const Eigen::VectorXf& lo, const Eigen::VectorXf& hi, Rng& rng);

  // [S] Eq. 3 on the input; returns the winner (largest leaky activation).
  int activate(const Eigen::Ref<const Eigen::VectorXf>& in);
  // Kohonen update of all units towards `in`, around `winner`, scaled by gain in [0, 1]
  // (the schedule advances by gain).
  void learn(const Eigen::Ref<const Eigen::VectorXf>& in, int winner, float gain);

  int units() const { return static_cast<int>(activation_.size()); }
  int dim() const { return static_cast<int>(weights_.rows()); }
  const Eigen::MatrixXf& weights() const { return weights_; }        // (dim x units)
  Eigen::MatrixXf& mutable_weights() { return weights_; }            // tests
  const Eigen::VectorXf& activation() const { return activation_; }  // (units), raw Eq. 3
  const Eigen::VectorXf& normalized() const { return normalized_; }  // (units), (1-beta) a
  float beta() const { return p_.beta; }
  float current_rate() const;
  float current_radius() const;
  double learning_steps() const { return k_; }

 private:
  SomParams p_;
  Eigen::MatrixXf weights_;              // (dim x units), column i = w_i
  Eigen::VectorXf activation_;           // (units)
  Eigen::VectorXf normalized_;           // (units)
  Eigen::VectorXi grid_row_, grid_col_;  // (units)
  double k_ = 0;
};

}  // namespace categorize::smm
