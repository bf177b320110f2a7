// src/models/smm/sensory_motor_map.cpp: [S] Eq. 3 activation and the Kohonen update.
#include "models/smm/sensory_motor_map.h"

#include <cmath>

namespace categorize::smm {

SensoryMotorMap::SensoryMotorMap(const SomParams& p, const Eigen::VectorXf& lo, const Eigen::VectorXf& hi, Rng& rng)
    : p_(p),
      weights_(p.dim, p.rows * p.cols),
      activation_(Eigen::VectorXf::Zero(p.rows * p.cols)),
      normalized_(Eigen::VectorXf::Zero(p.rows * p.cols)),
      grid_row_(p.rows * p.cols),
      grid_col_(p.rows * p.cols) {
  // random initial weights: "the weights in the SMM are initialized to random values" ([S] Fig 5)
  for (int i = 0; i < units(); ++i) {
    grid_row_[i] = i / p.cols;
    grid_col_[i] = i % p.cols;
    for (int d = 0; d < p.dim; ++d) weights_(d, i) = static_cast<float>(rng.uniform(lo[d], hi[d]));
  }
}

int SensoryMotorMap::activate(const Eigen::Ref<const Eigen::VectorXf>& in) {
  int winner = 0;
  const float keep = 1.0f - p_.beta;
  for (int i = 0; i < units(); ++i) {
    float d2 = 0;
    for (int d = 0; d < dim(); ++d) {
      const float diff = weights_(d, i) - in[d];
      d2 += diff * diff;
    }
    activation_[i] = p_.beta * activation_[i] + std::exp(-0.5f * d2);  // [S] Eq. 3
    normalized_[i] = keep * activation_[i];
    if (activation_[i] > activation_[winner]) winner = i;
  }
  return winner;
}

float SensoryMotorMap::current_rate() const {
  return p_.rate_final + (p_.rate - p_.rate_final) * static_cast<float>(std::exp(-k_ / p_.decay_steps));
}

float SensoryMotorMap::current_radius() const {
  return p_.radius_final + (p_.radius - p_.radius_final) * static_cast<float>(std::exp(-k_ / p_.decay_steps));
}

void SensoryMotorMap::learn(const Eigen::Ref<const Eigen::VectorXf>& in, int winner, float gain) {
  if (gain <= 0) return;
  const float alpha = gain * current_rate();
  const float sigma = current_radius();
  const float inv2s2 = 1.0f / (2.0f * sigma * sigma);
  for (int i = 0; i < units(); ++i) {
    const float dr = static_cast<float>(grid_row_[i] - grid_row_[winner]);
    const float dc = static_cast<float>(grid_col_[i] - grid_col_[winner]);
    const float h = std::exp(-(dr * dr + dc * dc) * inv2s2);  // Kohonen neighbourhood
    const float step = alpha * h;
    if (step < 1e-7f) continue;
    for (int d = 0; d < dim(); ++d) weights_(d, i) += step * (in[d] - weights_(d, i));
  }
  k_ += gain;
}

}  // namespace categorize::smm
