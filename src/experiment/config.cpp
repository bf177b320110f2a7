// src/experiment/config.cpp: gathers the parameter tables and applies settings to them.
#include "experiment/config.h"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <map>
#include <regex>
#include <set>

namespace categorize::experiment {

namespace fs = std::filesystem;

const ParamTable<RunParams>& run_param_table() {
  static const ParamTable<RunParams> t = [] {
    ParamTable<RunParams> p;
    p.text("experiment.name", &RunParams::name, "", {},
           "name of the run; empty = the experiment file's stem (\"default\" for the built-in one)")
        .text("experiment.model", &RunParams::model, "reentrant", {"reentrant", "smm"},
              "the architecture: reentrant = [H] visual-haptic reentry, smm = [S] sensory-motor map")
        .integer("experiment.trials", &RunParams::trials, 4, Bounds::closed(1, 100000), "1",
                 "independent seeded trials; 4 keeps the default run near a minute on 2 cores")
        .integer("experiment.seed", &RunParams::seed, 1, Bounds::closed(0, 9007199254740991.0), "1",
                 "base seed; each trial's seed is derived from (seed, trial index) only")
        .text("experiment.output", &RunParams::output, "", {},
              "run folder, relative to the working directory; empty = out/<name>")
        .integer("experiment.max_steps", &RunParams::max_steps, 30000, Bounds::closed(1, 100000000), "step",
                 "step cap (0.1 s each): a stuck trial still ends, flagged in trials.csv")
        .text("experiment.stop_kind", &RunParams::stop_kind, "plain", {},
              "object kind whose encounters end a trial ([H] Fig 7: non-conductive objects)")
        .integer("experiment.stop_encounters", &RunParams::stop_encounters, 40, Bounds::closed(1, 100000),
                 "1", "a trial ends after this many encounters of stop_kind ([H] Fig 7: 40)")
        .integer("output.trajectory_every", &RunParams::trajectory_every, 5, Bounds::closed(1, 1000000), "step",
                 "trajectory.csv subsampling: 0.5 s between rows draws smooth Fig 6 paths")
        .integer("output.sync_window", &RunParams::sync_window, 50, Bounds::closed(2, 100000), "step",
                 "sliding window of the sync.csv correlations: 5 s, about one encounter")
        .real("encounter.attend_distance", &RunParams::attend_distance, 0.09, Bounds::above(0), "m",
              "an object whose centre comes this close to the robot's centre in front starts an encounter: "
              "half the body (27.5 mm) plus about 60 mm, where the IR skin and the fovea both see it")
        .real("encounter.attend_angle", &RunParams::attend_angle, 0.6, Bounds::open(0, 3.1416), "rad",
              "... within this angle of the heading (about the fovea's reach, +-35 degrees)")
        .real("encounter.leave_distance", &RunParams::leave_distance, 0.14, Bounds::above(0), "m",
              "the encounter ends when the object's centre is this far from the robot's centre "
              "(hysteresis above attend_distance, so jitter does not split an encounter)")
        .boolean("encounter.drop_switched", &RunParams::drop_switched, true,
                 "an open encounter of object A that ends because the gripper closes on another object B is dropped "
                 "(no outcome): the robot was attending to B; A had mostly been swept through the window in a turn "
                 "(14 Dec diagnosis: 125 of 133 such A behind or beside the robot at the grip). false = A is booked "
                 "ignored / left. Measured, docs/MODEL.md")
        .boolean("experiment.same_layout", &RunParams::same_layout, false,
                 "every trial places objects, start pose and respawns from trial 0's seed (sensor noise and the "
                 "model still follow the trial's own seed). [S] ran its 50 trials in one identical layout")
        .integer("experiment.measure_encounters", &RunParams::measure_encounters, 20, Bounds::closed(1, 100000), "1",
                 "smm: encounters of each kind measured before learning (learning off) and after learning "
                 "([S] Table 1: 20 pegs of each type)")
        .integer("experiment.learning_encounters", &RunParams::learning_encounters, 100, Bounds::closed(0, 1000000),
                 "1", "smm: encounters (all kinds) of the learning phase between the two measurements: [S] measured "
                 "after the robot had 'encountered a large number of pegs'");
    return p;
  }();
  return t;
}

namespace {

// One parameter struct bound to its table, type-erased so all tables are handled alike.
struct Section {
  std::string title;                 // TOML table header for printing ("" = group by key)
  std::string prefix;                // prepended to the table's keys ("objects.plain.")
  const std::vector<ParamSpec>* specs = nullptr;
  std::function<std::string(const std::string&, const Value&)> set;
  std::function<Value(const std::string&)> get;
};

template <class P>
Section bind(const ParamTable<P>& t, P& p, std::string title = "", std::string prefix = "") {
  return {std::move(title), std::move(prefix), &t.specs(),
          [&t, &p](const std::string& k, const Value& v) { return t.set(p, k, v); },
          [&t, &p](const std::string& k) { return t.get(p, k); }};
}

std::vector<world::ObjectKind> model_default_objects(const std::string& model) {
  return model == "smm" ? world::default_objects_s() : world::default_objects_h();
}

std::vector<Section> sections(Experiment& e) {
  std::vector<Section> s;
  s.push_back(bind(run_param_table(), e.run));
  s.push_back(bind(world::world_param_table(), e.world));
  if (e.run.model == "smm")
    s.push_back(bind(smm::smm_param_table(), e.smm));
  else
    s.push_back(bind(reentrant::reentrant_param_table(), e.reentrant));
  for (auto& kind : e.objects)
    s.push_back(bind(world::object_kind_table(), kind, "objects." + kind.name, "objects." + kind.name + "."));
  return s;
}

bool before(const Problem& a, const Problem& b) {
  return std::tie(a.where.file, a.where.line, a.where.column, a.key) <
         std::tie(b.where.file, b.where.line, b.where.column, b.key);
}

std::string type_problem(const Setting& s, const ParamSpec& spec) {
  return fmt::format("must be {}, not {} (allowed: {})", kind_name(spec.kind),
                     s.toml_type == "array" ? "an array" : "a date", spec.allowed());
}

// "plain" for "objects.plain.count"; "" if the key is not an object kind's
std::string kind_of(const std::string& key) {
  const auto dot = key.find('.', 8);
  return key.rfind("objects.", 0) == 0 && dot != std::string::npos ? key.substr(8, dot - 8) : "";
}

}  // namespace

Experiment load_experiment(const std::optional<fs::path>& file, const std::vector<std::string>& overrides) {
  std::vector<Problem> problems;
  Settings settings;
  if (file) settings = read_settings(*file, problems);
  std::set<std::string> file_names;  // the object kinds the file names, before --set may replace their entries
  for (const auto& [key, s] : settings)
    if (const auto kind = kind_of(key); !kind.empty()) file_names.insert(kind);
  for (std::size_t i = 0; i < overrides.size(); ++i)
    apply_override(settings, overrides[i], static_cast<int>(i + 1), problems);
  // a file that could not be read or parsed: the keys that were read are still checked, but not
  // the relations between keys (the missing file may have set the other key)
  const bool complete = problems.empty();
  auto fail = [&] {
    std::stable_sort(problems.begin(), problems.end(), before);
    throw BadInput(problems);
  };

  Experiment e;
  e.source = file ? file->string() : "(built-in default)";
  e.run = run_param_table().defaults();
  e.world = world::world_param_table().defaults();
  e.reentrant = reentrant::reentrant_param_table().defaults();
  e.smm = smm::smm_param_table().defaults();

  // the model decides which model.* keys exist and which objects are the default
  if (auto it = settings.find("experiment.model"); it != settings.end() && it->second.value) {
    const auto* spec = run_param_table().find("experiment.model");
    if (auto problem = spec->check(*it->second.value); !problem.empty()) {
      problems.push_back({it->second.where, "experiment.model", problem});
      fail();
    }
    e.run.model = std::get<std::string>(*it->second.value);
  }

  // object kinds: the [objects.NAME] tables of the file are the whole set (none = the model's
  // defaults); --set objects.NAME.KEY changes a kind of that set or adds a new one
  std::set<std::string> set_names;
  for (const auto& [key, s] : settings) {
    if (key.rfind("objects.", 0) != 0) continue;
    const auto kind = kind_of(key);
    if (kind.empty())
      problems.push_back({s.where, key, "objects are tables: [objects.NAME] with count, diameter, ..."});
    else if (!file_names.count(kind))
      set_names.insert(kind);
  }
  const auto defaults = model_default_objects(e.run.model);
  auto default_kind = [&](const std::string& name) {
    auto kind = world::object_kind_table().defaults();
    for (const auto& d : defaults)
      if (d.name == name) kind = d;
    kind.name = name;
    return kind;
  };
  if (file_names.empty()) e.objects = defaults;
  for (const auto& name : file_names) e.objects.push_back(default_kind(name));
  for (const auto& name : set_names)
    if (std::none_of(e.objects.begin(), e.objects.end(), [&](const auto& k) { return k.name == name; }))
      e.objects.push_back(default_kind(name));

  auto bound = sections(e);
  std::map<std::string, std::pair<Section*, const ParamSpec*>> index;
  std::vector<std::string> known;
  for (auto& sec : bound)
    for (const auto& spec : *sec.specs) {
      index[sec.prefix + spec.key] = {&sec, &spec};
      known.push_back(sec.prefix + spec.key);
    }

  for (const auto& [key, s] : settings) {
    auto it = index.find(key);
    if (it == index.end()) {
      // a key of the other model: say which model it belongs to
      const bool smm = e.run.model == "smm";
      const auto& other = smm ? reentrant::reentrant_param_table().specs() : smm::smm_param_table().specs();
      if (std::any_of(other.begin(), other.end(), [&](const ParamSpec& o) { return o.key == key; })) {
        problems.push_back({s.where, key,
                            fmt::format("not a key of model {}: it belongs to model {} (experiment.model)", e.run.model,
                                        smm ? "reentrant" : "smm")});
        continue;
      }
      const auto guess = closest_key(key, known);
      problems.push_back({s.where, key, guess.empty() ? "unknown key (every key: categorize validate --reference)"
                                                      : fmt::format("unknown key (did you mean {}?)", guess)});
      continue;
    }
    auto [sec, spec] = it->second;
    if (!s.value) {
      problems.push_back({s.where, key, type_problem(s, *spec)});
      continue;
    }
    if (auto problem = sec->set(spec->key, *s.value); !problem.empty()) problems.push_back({s.where, key, problem});
  }

  if (!complete) fail();

  // relations between keys
  auto where_of = [&](const std::string& key) {
    auto it = settings.find(key);
    return it == settings.end() ? Location{e.source, 0, 0} : it->second.where;
  };
  if (e.run.leave_distance <= e.run.attend_distance)
    problems.push_back({where_of("encounter.leave_distance"), "encounter.leave_distance",
                        fmt::format("must be larger than encounter.attend_distance ({})",
                                    format_value(e.run.attend_distance))});
  bool stop_kind_found = false;
  std::string kind_names;
  for (const auto& k : e.objects) {
    stop_kind_found = stop_kind_found || k.name == e.run.stop_kind;
    kind_names += (kind_names.empty() ? "" : ", ") + k.name;
  }
  if (!stop_kind_found && e.run.model == "reentrant")
    problems.push_back({where_of("experiment.stop_kind"), "experiment.stop_kind",
                        fmt::format("\"{}\" is not an object kind (allowed: one of: {})", e.run.stop_kind,
                                    kind_names)});

  // relations each module checks itself (messages name their keys; each is reported where the
  // user set the first of its keys that the user set at all, else against the experiment)
  if (problems.empty()) {
    static const std::regex dotted_key("[a-z_]+\\.[a-z0-9_]+");
    auto add_lines = [&](const std::string& text) {
      std::size_t pos = 0;
      while (pos < text.size()) {
        auto end = text.find_first_of("\n;", pos);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(pos, end - pos);
        while (!line.empty() && line.front() == ' ') line.erase(0, 1);
        if (!line.empty()) {
          Problem p = bad_input(e.source, line).problems().front();
          for (std::sregex_iterator k(line.begin(), line.end(), dotted_key), none; k != none; ++k)
            if (settings.count(k->str())) {
              p.where = where_of(k->str());
              break;
            }
          problems.push_back(p);
        }
        pos = end + 1;
      }
    };
    try {
      world::validate(e.world, e.objects);
    } catch (const std::invalid_argument& ex) {
      add_lines(ex.what());
    }
    if (e.run.model == "smm")
      add_lines(smm::validate(e.smm));
    else
      try {
        reentrant::ReentrantModel check(e.reentrant, 0);
      } catch (const std::invalid_argument& ex) {
        add_lines(ex.what());
      }
  }
  if (!problems.empty()) fail();
  if (e.run.name.empty()) e.run.name = file ? file->stem().string() : "default";
  if (e.run.output.empty()) e.run.output = (fs::path("out") / e.run.name).string();
  return e;
}

const ParamSpec* find_param(const Experiment& e, const std::string& key) {
  Experiment copy = e;
  for (const auto& sec : sections(copy))
    for (const auto& spec : *sec.specs)
      if (sec.prefix + spec.key == key) return &spec;
  return nullptr;
}

Value get_param(const Experiment& e, const std::string& key) {
  Experiment copy = e;
  for (auto& sec : sections(copy))
    for (const auto& spec : *sec.specs)
      if (sec.prefix + spec.key == key) return sec.get(spec.key);
  return std::string{};
}

std::string set_param(Experiment& e, const std::string& key, const Value& v) {
  for (auto& sec : sections(e))
    for (const auto& spec : *sec.specs)
      if (sec.prefix + spec.key == key) return sec.set(spec.key, v);
  return "unknown key";
}

namespace {

std::string group_of(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? "" : key.substr(0, dot);
}

std::string leaf_of(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

// Prints a section's keys grouped under their TOML table headers, in order of first appearance.
void print_section(std::string& out, const Section& sec) {
  std::vector<std::string> groups;
  for (const auto& spec : *sec.specs) {
    const std::string g = group_of(sec.prefix + spec.key);
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  }
  for (const auto& g : groups) {
    out += fmt::format("\n[{}]\n", g);
    for (const auto& spec : *sec.specs) {
      const std::string full = sec.prefix + spec.key;
      if (group_of(full) != g) continue;
      const bool unitless = spec.unit == "-" || spec.unit == "1" || spec.unit.empty();
      out += fmt::format("{} = {}  # {}{}\n", leaf_of(full), format_value(sec.get(spec.key)),
                         unitless ? "" : spec.unit + "; ", spec.allowed());
    }
  }
}

}  // namespace

std::string resolved_toml(const Experiment& e) {
  Experiment copy = e;
  std::string out = e.source.empty() ? "# resolved configuration\n"
                                     : fmt::format("# resolved configuration of {}\n", e.source);
  for (const auto& sec : sections(copy)) print_section(out, sec);
  return out;
}

std::string parameter_reference_markdown() {
  std::string out =
      "# Parameter reference\n\n"
      "Generated by `categorize validate --reference` from the same tables that validate experiment\n"
      "files (src/*/params); do not edit by hand. Regenerate with `make docs`.\n";
  auto table = [&out](const std::string& title, const std::vector<ParamSpec>& specs, const std::string& prefix) {
    out += fmt::format("\n## {}\n\n| key | default | unit | allowed | meaning and reason |\n|---|---|---|---|---|\n",
                       title);
    for (const auto& s : specs) {
      std::string doc = s.doc;
      std::replace(doc.begin(), doc.end(), '|', '/');
      out += fmt::format("| `{}{}` | `{}` | {} | {} | {} |\n", prefix, s.key, format_value(s.default_value), s.unit,
                         s.allowed(), doc);
    }
  };
  table("Run", run_param_table().specs(), "");
  table("World", world::world_param_table().specs(), "");
  table("Objects (one table per kind: [objects.NAME])", world::object_kind_table().specs(), "objects.NAME.");
  table("Model `reentrant` ([H])", reentrant::reentrant_param_table().specs(), "");
  table("Model `smm` ([S])", smm::smm_param_table().specs(), "");
  return out;
}

}  // namespace categorize::experiment
