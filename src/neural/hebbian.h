// src/neural/hebbian.h: weighted sums onto attention maps ([H] Eq. 1) and value-gated Hebbian
// projections ([H] Eq. 3).
//
//   [H] Eq. 1   a_i^AM(t) = sum_j a_j^FM w_ij^FM + sum_j a_j^s w_ij^s
//   [H] Eq. 3   dw_ij = v(t) ( eta a_i a_j - epsilon a_i w_ij )      (i post, j pre)
//
// Eq. 3 per connection: w <- w (1 - v epsilon a_i) + v eta a_i a_j. Under a fixed a_i > 0,
// a_j and v > 0 it relaxes to w* = eta a_j / epsilon at rate v epsilon a_i per step; with
// v = 0 nothing changes; with a_j = 0 the weight decays geometrically by (1 - v epsilon a_i).
#pragma once
#include <Eigen/Core>

namespace categorize::neural {

// A learned projection pre (n_pre) -> post (n_post).
class HebbianProjection {
 public:
  HebbianProjection(int n_post, int n_pre, float initial_weight);

  // out = W a_pre  (the projection's contribution to a weighted sum, [H] Eq. 1 / Eq. 2)
  void propagate(const Eigen::Ref<const Eigen::VectorXf>& a_pre, Eigen::Ref<Eigen::VectorXf> out) const;
  // out += W a_pre
  void accumulate(const Eigen::Ref<const Eigen::VectorXf>& a_pre, Eigen::Ref<Eigen::VectorXf> out) const;

  // [H] Eq. 3; no-op when v == 0. Allocates nothing.
  void learn(float v, float eta, float epsilon, const Eigen::Ref<const Eigen::VectorXf>& a_post,
             const Eigen::Ref<const Eigen::VectorXf>& a_pre);

  const Eigen::MatrixXf& weights() const { return w_; }
  Eigen::MatrixXf& weights() { return w_; }
  // mean weight from pre units [pre0, pre0+npre) onto post units [post0, post0+npost)
  double mean_block(int post0, int npost, int pre0, int npre) const;
  std::size_t connection_count() const { return static_cast<std::size_t>(w_.size()); }

 private:
  Eigen::MatrixXf w_;        // (n_post x n_pre) w_ij, i post, j pre
  Eigen::VectorXf keep_;     // (n_post) scratch: 1 - v epsilon a_i
};

}  // namespace categorize::neural
