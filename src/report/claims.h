// src/report/claims.h: the papers' claims that a run covers, each measured from the run's CSVs
// with the threshold of the reproduction lists (docs/REPRODUCTION.md): paper value, measured
// value (mean, sd, n trials), holds or not.
#pragma once
#include <string>
#include <vector>

#include "report/run_data.h"

namespace categorize::report {

struct Claim {
  std::string figure;     // "Fig 7", "Table 1"
  std::string statement;  // what must hold, with its threshold
  std::string paper;      // the paper's value
  std::string measured;   // mean (sd), n
  bool holds = false;
};

std::vector<Claim> claims(const RunData& run);

}  // namespace categorize::report
