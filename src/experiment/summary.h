// src/experiment/summary.h: run-level figures computed from the trials' encounters:
// the Fig 7 cumulative table, the trials table and the headline summary printed after a run.
#pragma once
#include <string>
#include <vector>

#include "experiment/trial.h"

namespace categorize::experiment {

// "# [H] architecture: N units, M connections" (for validate); "" for models without a count.
std::string describe_size(const Experiment& e);

// cumulative.csv ([H] Fig 7): for encounters 1..stop_encounters of stop_kind, mean and sd over
// trials of how many of the first k were explored (gripper closed: explored or collected) or ignored.
std::string cumulative_csv(const Experiment& e, const std::vector<TrialResult>& trials);

// table1.csv ([S] Table 1): measure,peg,phase,mean,sd over trials; per trial, steps_around is the
// mean number of circling steps over the measured encounters of a kind in a phase, grasped the
// number of them that ended with the gripper closed on the peg.
std::string table1_csv(const Experiment& e, const std::vector<TrialResult>& trials);

// trials.csv: one row per trial: seed, steps, status, reason, counts per kind and outcome.
std::string trials_csv(const Experiment& e, const std::vector<TrialResult>& trials);
// Reads back the encounters of a trial from its encounters.csv rows (for resumed runs).
std::vector<Encounter> parse_encounters(const std::string& rows);

// A few lines of headline figures for the terminal.
std::string headline(const Experiment& e, const std::vector<TrialResult>& trials);

}  // namespace categorize::experiment
