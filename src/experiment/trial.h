// src/experiment/trial.h: one seeded trial: world + model wired together, the encounter
// bookkeeping (the only place that looks at ground truth, to label and count, never to steer),
// and the trial's rows for the run-level CSVs.
#pragma once
#include <atomic>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "experiment/config.h"

namespace categorize::experiment {

// [H] Fig 6: the "after" trajectory begins once the robot has encountered this many objects of
// each kind (the Fig 6 claim, its drawing, and the layout in objects.csv written at that step)
constexpr int kFig6EachKind = 10;

struct Encounter {
  int index = 0;       // 1-based, over all kinds
  int kind_index = 0;  // 1-based ordinal among this kind's encounters
  long step = 0;       // step at which it ended
  int object = 0;
  std::string kind;
  std::string outcome;  // reentrant: explored / collected / ignored; smm: grasped / left
  long steps_around = 0;  // steps the encounter lasted
  std::string phase;      // smm: before / learning / after; reentrant: empty
};

// CSV rows of one trial (no header); the batch writes them per trial and assembles them.
struct TrialResult {
  std::int64_t index = 0;
  std::uint64_t seed = 0;
  long steps = 0;
  std::string status = "ok";  // ok / failed
  std::string reason;         // why it failed
  std::vector<Encounter> encounters;
  std::map<std::string, std::string> tables;  // file name -> rows (encounters.csv, sync.csv, ...)
};

// Runs trial `index` of `e`. `stop` is polled between steps (Ctrl-C); `steps_done` counts steps
// for progress. Exceptions and NaNs end the trial as failed, never the batch.
TrialResult run_trial(const Experiment& e, std::int64_t index, const std::atomic<bool>& stop,
                      std::atomic<long>& steps_done);

// The [H] controller's parameters for this experiment: the model keys, and the robot's own camera
// mount (the image row of the horizon) from camera.horizon_row.
reentrant::ReentrantParams controller_params(const Experiment& e);

// The run-level CSV files of a model, with their headers, in the order they are written.
struct TableSpec {
  std::string file;
  std::string header;
};
std::vector<TableSpec> trial_tables(const Experiment& e);

// Fills the phase and steps_around of each encounter from the trial's phases.csv rows (smm).
void label_phases(TrialResult& r);

}  // namespace categorize::experiment
