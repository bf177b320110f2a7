// src/neural/population_code.h: Gaussian population codes. A scalar x is represented by n units
// with preferred values p_k spread linearly, a_k = amplitude * exp(-(x - p_k)^2 / (2 sigma^2)).
// [H] 3.4: "the connections between the sensory map and the feature map are chosen such that
// they result in a population coding of the average sensory activity".
#pragma once
#include <Eigen/Core>

namespace categorize::neural {

struct PopulationCode {
  int n = 10;            // units
  double first = 0.0;    // preferred value of unit 0
  double last = 1.0;     // preferred value of unit n-1
  double sigma = 0.1;    // tuning width, same unit as x

  double preferred(int k) const { return n == 1 ? first : first + (last - first) * k / (n - 1); }
  // out(k) = amplitude * exp(-(x - p_k)^2 / (2 sigma^2)); out must have n entries
  void encode(double x, double amplitude, Eigen::Ref<Eigen::VectorXf> out) const;
  // centre of mass of the (positive part of the) activity; `fallback` if all <= 0
  double decode(const Eigen::Ref<const Eigen::VectorXf>& a, double fallback) const;
};

}  // namespace categorize::neural
