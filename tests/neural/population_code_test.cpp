// tests/neural/population_code_test.cpp: Gaussian population codes.
#include "neural/population_code.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace categorize::neural;

TEST(PopulationCode, PeakSitsAtTheUnitPreferringTheValue) {
  const PopulationCode code{100, 0.0, 99.0, 3.0};
  Eigen::VectorXf a(100);
  for (double x : {0.0, 17.0, 50.0, 99.0}) {
    code.encode(x, 1.0, a);
    Eigen::Index k;
    a.maxCoeff(&k);
    EXPECT_EQ(k, static_cast<Eigen::Index>(x));
    EXPECT_FLOAT_EQ(a(k), 1.0f);
  }
}

TEST(PopulationCode, WidthIsSigma) {
  const PopulationCode code{101, 0.0, 1.0, 0.1};
  Eigen::VectorXf a(101);
  code.encode(0.5, 2.0, a);
  EXPECT_NEAR(a(60), 2.0 * std::exp(-0.5), 1e-6);  // one sigma away
  EXPECT_NEAR(a(40), 2.0 * std::exp(-0.5), 1e-6);
  EXPECT_NEAR(a(70), 2.0 * std::exp(-2.0), 1e-6);  // two sigma away
}

TEST(PopulationCode, DecodesTheEncodedValueAwayFromTheEnds) {
  const PopulationCode code{10, -0.25, 1.25, 0.12};
  Eigen::VectorXf a(10);
  for (double x : {0.0, 0.2, 0.5, 0.8, 1.0}) {
    code.encode(x, 1.0, a);
    EXPECT_NEAR(code.decode(a, -1), x, 0.02) << x;
  }
  EXPECT_EQ(code.decode(Eigen::VectorXf::Zero(10), -1), -1);
}

TEST(PopulationCode, ZeroAmplitudeIsSilent) {
  const PopulationCode code{10, 0, 1, 0.1};
  Eigen::VectorXf a(10);
  code.encode(0.3, 0.0, a);
  EXPECT_EQ(a.cwiseAbs().maxCoeff(), 0.0f);
}
