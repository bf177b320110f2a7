// src/experiment/config.h: an experiment file -> one validated, fully resolved Experiment.
// Every key comes from a module's ParamTable (default, unit, range, reason); this file only
// gathers the tables, applies the settings and reports every problem at once.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/params.h"
#include "experiment/settings.h"
#include "models/reentrant/model.h"
#include "models/smm/smm_model.h"
#include "world/world.h"

namespace categorize::experiment {

// The run itself: which model, how many trials, when a trial ends, what is logged.
struct RunParams {
  std::string name;         // "" = the file's stem ("default" for the built-in experiment)
  std::string model;        // "reentrant" ([H]) or "smm" ([S])
  std::int64_t trials = 0;
  std::int64_t seed = 0;    // base seed; trial k runs with trial_seed(seed, k)
  std::string output;       // run folder; "" = out/<name>
  std::int64_t max_steps = 0;        // step cap: a trial that reaches it ends and is flagged
  std::string stop_kind;             // a trial ends after `stop_encounters` encounters of this kind
  std::int64_t stop_encounters = 0;
  std::int64_t trajectory_every = 0;  // trajectory.csv: one row every N steps
  std::int64_t sync_window = 0;       // sync.csv: sliding correlation window, steps
  double attend_distance = 0;  // m: an object this close in front of the robot starts an encounter
  double attend_angle = 0;     // rad: ... within this angle of the heading
  double leave_distance = 0;   // m: the encounter ends when the object is this far away
  bool drop_switched = false;  // an encounter ended by a grip on another object has no outcome
  // [S] protocol
  bool same_layout = false;            // every trial in the layout (and world noise) of trial 0
  std::int64_t measure_encounters = 0;   // per kind, in each of the before / after phases
  std::int64_t learning_encounters = 0;  // encounters of the learning phase between them
};
const ParamTable<RunParams>& run_param_table();

struct Experiment {
  std::string source;  // the file as given, or "(built-in default)"
  RunParams run;
  world::WorldParams world;
  std::vector<world::ObjectKind> objects;
  reentrant::ReentrantParams reentrant;
  smm::SmmParams smm;
};

// Loads and validates; throws BadInput listing every problem. No file = the built-in default.
Experiment load_experiment(const std::optional<std::filesystem::path>& file,
                           const std::vector<std::string>& overrides = {});

// The spec of a key of this experiment (model keys depend on the model; objects.NAME.FIELD), or null.
const ParamSpec* find_param(const Experiment& e, const std::string& key);
// The current value of a key of this experiment (the key must exist: see find_param).
Value get_param(const Experiment& e, const std::string& key);
// Sets a key of an experiment after checking it; returns the problem or "".
std::string set_param(Experiment& e, const std::string& key, const Value& v);

// The fully resolved configuration as TOML (every key, with unit and allowed range as comments).
std::string resolved_toml(const Experiment& e);

// Reference table of every key (markdown), generated from the same tables that validate.
std::string parameter_reference_markdown();

}  // namespace categorize::experiment
