// src/report/run_data.h: a finished run folder read back: its configuration and CSV tables.
// The report never re-runs trials; a folder from another machine or a merge reports the same.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "experiment/config.h"

namespace categorize::report {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const;  // index, or throws naming the column
  double number(std::size_t row, const std::string& name) const;
};

struct RunData {
  std::filesystem::path dir;
  experiment::Experiment experiment;
  std::string config_hash;  // from manifest.json
  std::string version;
  std::map<std::string, Table> tables;  // file name -> table
  const Table& table(const std::string& file) const;
  // from trials.csv; ok_only: those with status ok (the ones the summary tables average)
  std::vector<std::int64_t> trial_ids(bool ok_only = false) const;
};

// An smm.csv row's most active unit (columns first_unit.. are the units' activations). An encounter
// whose peak is <= 0 has no active unit and so no winner (the random map before learning can be that
// far from every input): unit = -1.
struct SmmPeak {
  int unit = -1;
  double activation = 0;
};
SmmPeak smm_peak(const std::vector<std::string>& row, int first_unit);

// Reads the run folder; a missing file is BadInput naming it.
RunData read_run(const std::filesystem::path& dir);

}  // namespace categorize::report
