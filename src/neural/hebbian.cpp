// src/neural/hebbian.cpp: value-gated Hebbian projection ([H] Eqs. 1, 3).
#include "neural/hebbian.h"

namespace categorize::neural {

HebbianProjection::HebbianProjection(int n_post, int n_pre, float initial_weight)
    : w_(Eigen::MatrixXf::Constant(n_post, n_pre, initial_weight)), keep_(Eigen::VectorXf::Zero(n_post)) {}

void HebbianProjection::propagate(const Eigen::Ref<const Eigen::VectorXf>& a_pre,
                                  Eigen::Ref<Eigen::VectorXf> out) const {
  out.noalias() = w_ * a_pre;  // [H] Eq. 1 term
}

void HebbianProjection::accumulate(const Eigen::Ref<const Eigen::VectorXf>& a_pre,
                                   Eigen::Ref<Eigen::VectorXf> out) const {
  out.noalias() += w_ * a_pre;
}

void HebbianProjection::learn(float v, float eta, float epsilon, const Eigen::Ref<const Eigen::VectorXf>& a_post,
                              const Eigen::Ref<const Eigen::VectorXf>& a_pre) {
  if (v == 0.0f) return;
  // [H] Eq. 3: decay term -v epsilon a_i w_ij (row-wise), then the Hebbian term v eta a_i a_j
  keep_ = Eigen::VectorXf::Ones(keep_.size()) - (v * epsilon) * a_post;
  w_.array().colwise() *= keep_.array();
  w_.noalias() += ((v * eta) * a_post) * a_pre.transpose();
}

double HebbianProjection::mean_block(int post0, int npost, int pre0, int npre) const {
  return static_cast<double>(w_.block(post0, pre0, npost, npre).mean());
}

}  // namespace categorize::neural
