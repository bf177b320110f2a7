// src/neural/field.h: leaky-integrator neuronal fields ([H] Eq. 2) and the fixed lateral
// connectivity (local excitation, longer-range inhibition) of a feature map.
//
//   [H] Eq. 2   a_i(t) = beta a_i(t-1) + alpha [ sum_j a_j^r w_ij^r + sum_j a_j^s w_ij^s ]
//
// With a constant input I the field relaxes geometrically, a(t) - a* = beta^t (a(0) - a*),
// to the fixed point a* = alpha I / (1 - beta); with a step of dt the time constant is
// tau = -dt / ln(beta).
#pragma once
#include <Eigen/Core>

namespace categorize::neural {

class LeakyField {
 public:
  // n units, decay beta in (0, 1), attack alpha in (0, 1); activity clipped to [lo, hi]
  // after each step (lo = -inf, hi = +inf gives the pure linear Eq. 2).
  LeakyField(int n, float alpha, float beta, float lo, float hi);

  // [H] Eq. 2 with the summed weighted input (recurrent + sensory) already in `input` (n).
  void step(const Eigen::VectorXf& input);
  void reset() { a_.setZero(); }

  const Eigen::VectorXf& activity() const { return a_; }  // (n)
  Eigen::VectorXf& activity() { return a_; }
  int size() const { return static_cast<int>(a_.size()); }
  float alpha() const { return alpha_; }
  float beta() const { return beta_; }

 private:
  float alpha_, beta_, lo_, hi_;
  Eigen::VectorXf a_;  // (n) activity a_i(t)
};

// Fixed lateral weights of a 1-D feature map of n units: w_ij = exc for 0 < |i-j| <= exc_radius,
// -inh for exc_radius < |i-j| <= inh_radius, 0 otherwise (and on the diagonal).
// Returned as (n x n); nonzero_count() of it is the connection count.
Eigen::MatrixXf lateral_weights(int n, int exc_radius, float exc, int inh_radius, float inh);

// Number of nonzero entries of a weight matrix (a connection count).
std::size_t nonzero_count(const Eigen::MatrixXf& w);

}  // namespace categorize::neural
