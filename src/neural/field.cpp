// src/neural/field.cpp: leaky-integrator field ([H] Eq. 2) and lateral weights.
#include "neural/field.h"

#include <cstdlib>
#include <stdexcept>

namespace categorize::neural {

LeakyField::LeakyField(int n, float alpha, float beta, float lo, float hi)
    : alpha_(alpha), beta_(beta), lo_(lo), hi_(hi), a_(Eigen::VectorXf::Zero(n)) {
  if (!(alpha > 0 && alpha < 1)) throw std::invalid_argument("LeakyField: alpha must be in (0, 1)");
  if (!(beta > 0 && beta < 1)) throw std::invalid_argument("LeakyField: beta must be in (0, 1)");
  if (!(lo < hi)) throw std::invalid_argument("LeakyField: need lo < hi");
}

void LeakyField::step(const Eigen::VectorXf& input) {
  // [H] Eq. 2
  a_ = beta_ * a_ + alpha_ * input;
  // DEVIATION [H] Eq. 2: activity clipped to [lo, hi]; the paper's rule is linear, but with
  // local excitation and learned reentry a linear field can run away.
  a_ = a_.cwiseMax(lo_).cwiseMin(hi_);
}

Eigen::MatrixXf lateral_weights(int n, int exc_radius, float exc, int inh_radius, float inh) {
  Eigen::MatrixXf w = Eigen::MatrixXf::Zero(n, n);  // (n x n) post x pre
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int d = std::abs(i - j);
      if (d == 0) continue;
      if (d <= exc_radius) w(i, j) = exc;
      else if (d <= inh_radius) w(i, j) = -inh;
    }
  return w;
}

std::size_t nonzero_count(const Eigen::MatrixXf& w) {
  return static_cast<std::size_t>((w.array() != 0.0f).count());
}

}  // namespace categorize::neural
