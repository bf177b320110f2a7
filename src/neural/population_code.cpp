// src/neural/population_code.cpp: Gaussian population codes.
#include "neural/population_code.h"

#include <cmath>

namespace categorize::neural {

void PopulationCode::encode(double x, double amplitude, Eigen::Ref<Eigen::VectorXf> out) const {
  const double inv = 1.0 / (2.0 * sigma * sigma);
  for (int k = 0; k < n; ++k) {
    const double d = x - preferred(k);
    out(k) = static_cast<float>(amplitude * std::exp(-d * d * inv));
  }
}

double PopulationCode::decode(const Eigen::Ref<const Eigen::VectorXf>& a, double fallback) const {
  double s = 0, sx = 0;
  for (int k = 0; k < n; ++k) {
    const double w = a(k) > 0 ? a(k) : 0.0;
    s += w;
    sx += w * preferred(k);
  }
  return s > 0 ? sx / s : fallback;
}

}  // namespace categorize::neural
