// tests/neural/field_test.cpp: [H] Eq. 2 against its analytic solution.
#include "neural/field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace categorize::neural;

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
}

// a(t) = a* (1 - beta^t), a* = alpha I / (1 - beta), for a field starting at rest
TEST(LeakyField, RelaxesToTheFixedPointAlongTheAnalyticCurve) {
  for (float beta : {0.5f, 0.8f, 0.9f, 0.97f})
    for (float alpha : {0.1f, 0.3f, 0.7f}) {
      LeakyField f(3, alpha, beta, -kInf, kInf);
      const Eigen::VectorXf input = Eigen::Vector3f(1.0f, -0.5f, 2.0f);
      const Eigen::VectorXf fixed = alpha * input / (1 - beta);
      for (int t = 1; t <= 400; ++t) {
        f.step(input);
        const Eigen::VectorXf expect = fixed * (1 - std::pow(beta, t));
        ASSERT_LT((f.activity() - expect).cwiseAbs().maxCoeff(), 2e-5f * (1 + fixed.cwiseAbs().maxCoeff()))
            << "alpha " << alpha << " beta " << beta << " t " << t;
      }
      EXPECT_NEAR(f.activity()(2), fixed(2), 1e-4f * fixed(2));
    }
}

// the time constant in steps is -1/ln(beta): the first step at which 1 - 1/e of the fixed point
// is reached is ceil(-1/ln beta)
TEST(LeakyField, TimeConstantFollowsBeta) {
  for (float beta : {0.6f, 0.85f, 0.95f}) {
    LeakyField f(1, 1 - beta, beta, -kInf, kInf);
    const Eigen::VectorXf input = Eigen::VectorXf::Ones(1);
    int t = 0;
    while (f.activity()(0) < 1 - std::exp(-1.0f)) f.step(input), ++t;
    EXPECT_EQ(t, static_cast<int>(std::ceil(-1.0 / std::log(static_cast<double>(beta))))) << beta;
  }
}

TEST(LeakyField, DecaysGeometricallyWithoutInput) {
  LeakyField f(1, 0.2f, 0.8f, -kInf, kInf);
  f.activity()(0) = 1;
  const Eigen::VectorXf zero = Eigen::VectorXf::Zero(1);
  for (int t = 1; t <= 20; ++t) {
    f.step(zero);
    EXPECT_NEAR(f.activity()(0), std::pow(0.8f, t), 1e-6f);
  }
}

TEST(LeakyField, ClipsToItsBounds) {
  LeakyField f(2, 0.5f, 0.5f, 0.0f, 1.0f);
  const Eigen::VectorXf input = Eigen::Vector2f(10.0f, -10.0f);
  f.step(input);
  EXPECT_EQ(f.activity()(0), 1.0f);
  EXPECT_EQ(f.activity()(1), 0.0f);
}

TEST(LeakyField, RejectsParametersOutsideTheirRange) {
  EXPECT_THROW(LeakyField(1, 0.2f, 1.0f, 0, 1), std::invalid_argument);
  EXPECT_THROW(LeakyField(1, 0.0f, 0.5f, 0, 1), std::invalid_argument);
}

TEST(LateralWeights, LocalExcitationThenInhibition) {
  const Eigen::MatrixXf w = lateral_weights(20, 2, 0.1f, 5, 0.05f);
  EXPECT_EQ(w(10, 10), 0.0f);
  EXPECT_EQ(w(10, 12), 0.1f);
  EXPECT_EQ(w(10, 13), -0.05f);
  EXPECT_EQ(w(10, 15), -0.05f);
  EXPECT_EQ(w(10, 16), 0.0f);
  // interior units have 2*2 excitatory and 2*3 inhibitory partners
  EXPECT_EQ((w.row(10).array() > 0).count(), 4);
  EXPECT_EQ((w.row(10).array() < 0).count(), 6);
  EXPECT_EQ(nonzero_count(w), static_cast<std::size_t>((w.array() != 0).count()));
}
