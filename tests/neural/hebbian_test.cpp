// tests/neural/hebbian_test.cpp: [H] Eq. 3 dw_ij = v (eta a_i a_j - epsilon a_i w_ij), and Eq. 1 sums.
#include "neural/hebbian.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace categorize::neural;

TEST(Hebbian, OneStepIsEquationThree) {
  HebbianProjection p(2, 3, 0.1f);
  const Eigen::Vector2f post(0.5f, 0.0f);
  const Eigen::Vector3f pre(1.0f, 0.2f, 0.0f);
  const float v = 0.8f, eta = 0.05f, eps = 0.1f;
  p.learn(v, eta, eps, post, pre);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(p.weights()(i, j), 0.1f + v * (eta * post(i) * pre(j) - eps * post(i) * 0.1f), 1e-7f) << i << j;
}

TEST(Hebbian, GrowsTowardEtaAjOverEpsilonUnderFixedCorrelation) {
  HebbianProjection p(1, 2, 0.0f);
  const Eigen::VectorXf post = Eigen::VectorXf::Constant(1, 0.6f);
  const Eigen::Vector2f pre(0.9f, 0.3f);
  const float v = 0.5f, eta = 0.02f, eps = 0.05f;
  // analytic: w(t) = w* (1 - (1 - v eps a_i)^t), w* = eta a_j / eps
  const double k = 1 - v * eps * post(0);
  double prev = 0;
  for (int t = 1; t <= 2000; ++t) {
    p.learn(v, eta, eps, post, pre);
    for (int j = 0; j < 2; ++j) {
      const double fixed = eta * pre(j) / eps;
      ASSERT_NEAR(p.weights()(0, j), fixed * (1 - std::pow(k, t)), 1e-5 * fixed) << t;
    }
    ASSERT_GE(p.weights()(0, 0), prev);  // monotone growth
    prev = p.weights()(0, 0);
  }
  EXPECT_NEAR(p.weights()(0, 0), eta * 0.9 / eps, 1e-4);
  EXPECT_NEAR(p.weights()(0, 1), eta * 0.3 / eps, 1e-4);
}

TEST(Hebbian, DecaysWithEpsilonWhenThePresynapticUnitIsSilent) {
  HebbianProjection p(1, 1, 0.4f);
  const Eigen::VectorXf post = Eigen::VectorXf::Constant(1, 0.5f);
  const Eigen::VectorXf pre = Eigen::VectorXf::Zero(1);
  const float v = 1.0f, eps = 0.1f;
  for (int t = 1; t <= 50; ++t) {
    p.learn(v, 0.05f, eps, post, pre);
    ASSERT_NEAR(p.weights()(0, 0), 0.4 * std::pow(1 - v * eps * 0.5, t), 1e-6);
  }
}

TEST(Hebbian, NoChangeWithoutValue) {
  HebbianProjection p(4, 4, 0.3f);
  const Eigen::MatrixXf before = p.weights();
  const Eigen::VectorXf a = Eigen::VectorXf::Ones(4);
  for (int t = 0; t < 100; ++t) p.learn(0.0f, 0.1f, 0.1f, a, a);
  EXPECT_TRUE(p.weights() == before);
}

TEST(Hebbian, NoChangeWithoutPostsynapticActivity) {
  HebbianProjection p(2, 2, 0.3f);
  const Eigen::MatrixXf before = p.weights();
  p.learn(1.0f, 0.1f, 0.1f, Eigen::VectorXf::Zero(2), Eigen::VectorXf::Ones(2));
  EXPECT_TRUE(p.weights() == before);
}

TEST(Hebbian, PropagateIsTheWeightedSumOfEquationOne) {
  HebbianProjection p(2, 3, 0.0f);
  p.weights() << 1, 2, 3, -1, 0, 0.5;
  const Eigen::Vector3f pre(1, 1, 2);
  Eigen::Vector2f out;
  p.propagate(pre, out);
  EXPECT_FLOAT_EQ(out(0), 9);
  EXPECT_FLOAT_EQ(out(1), 0);
  p.accumulate(pre, out);
  EXPECT_FLOAT_EQ(out(0), 18);
  EXPECT_DOUBLE_EQ(p.mean_block(0, 1, 0, 2), 1.5);
  EXPECT_EQ(p.connection_count(), 6u);
}
