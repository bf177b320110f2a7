// src/core/stats.h: mean and sample standard deviation over trials, as every table reports them.
#pragma once
#include <cmath>
#include <vector>

namespace categorize {

struct MeanSd {
  double mean = 0;
  double sd = 0;  // sample sd (n - 1); 0 for fewer than two values
  int n = 0;
};

inline MeanSd mean_sd(const std::vector<double>& x) {
  MeanSd m;
  m.n = static_cast<int>(x.size());
  if (x.empty()) return m;
  for (double v : x) m.mean += v;
  m.mean /= m.n;
  if (m.n > 1) {
    double s = 0;
    for (double v : x) s += (v - m.mean) * (v - m.mean);
    m.sd = std::sqrt(s / (m.n - 1));
  }
  return m;
}

}  // namespace categorize
