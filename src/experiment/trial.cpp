// src/experiment/trial.cpp: wires world and model for one trial and keeps the books.
#include "experiment/trial.h"

#include <fmt/format.h>

#include <cmath>
#include <memory>

#include "core/random.h"
#include "output/files.h"
#include "world/world.h"

namespace categorize::experiment {

reentrant::ReentrantParams controller_params(const Experiment& e) {
  reentrant::ReentrantParams p = e.reentrant;
  p.horizon_row = e.world.camera_horizon_row;
  return p;
}

namespace {

// The last `capacity` samples of a series, oldest first; preallocated, so pushing never allocates.
class Window {
 public:
  explicit Window(std::size_t capacity) : v_(capacity) {}
  void push(double x) {
    v_[(start_ + n_) % v_.size()] = x;
    if (n_ < v_.size())
      ++n_;
    else
      start_ = (start_ + 1) % v_.size();
  }
  std::size_t size() const { return n_; }
  double operator[](std::size_t i) const { return v_[(start_ + i) % v_.size()]; }
  double back() const { return (*this)[n_ - 1]; }

 private:
  std::vector<double> v_;
  std::size_t start_ = 0, n_ = 0;
};

// Pearson correlation of two windows; 0 while undefined.
double correlation(const Window& a, const Window& b) {
  const double n = static_cast<double>(a.size());
  if (a.size() < 2) return 0;
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma /= n, mb /= n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double da = a[i] - ma, db = b[i] - mb;
    sab += da * db, saa += da * da, sbb += db * db;
  }
  if (saa <= 1e-300 || sbb <= 1e-300) return 0;
  return sab / std::sqrt(saa * sbb);
}

// [S]: the experimenter takes a lifted peg out of the gripper one control step after the world
// first reports it lifted: the robot has then sensed the lift once (the weight sensor is [S]'s
// value signal; taken at once, the model never saw it, because taking re-reads the sensors).
class Collector {
 public:
  bool take(world::World& w) {  // after each step; true when an object was taken
    const bool now = pending_ && w.held_object() >= 0;
    pending_ = !now && w.held_object() >= 0 && w.held_object_lifted();
    if (now) w.take_held_object();
    return now;
  }

 private:
  bool pending_ = false;
};

// Tracks which object the robot is attending to, from ground truth, to label encounters.
class EncounterBook {
 public:
  struct Outcomes {
    const char* collected;  // gripped and lifted
    const char* gripped;    // gripper closed on it, released
    const char* neither;    // left without closing the gripper on it
  };
  EncounterBook(const RunParams& p, const world::World& w, Outcomes names)
      : p_(p), w_(w), names_(names), per_kind_(w.kinds().size(), 0) {}
  int current() const { return current_; }
  void count_circling() { ++circling_; }

  // Returns the object of the encounter now under way (-1 if none) after looking at the world.
  int update() {
    const auto pose = w_.robot_pose();
    const auto& objects = w_.objects();
    if (current_ >= 0) {
      const auto& o = objects[current_];
      if (!o.present || distance(pose, o) > p_.leave_distance) close();
    }
    if (current_ < 0) {
      double best = p_.attend_distance;
      for (std::size_t i = 0; i < objects.size(); ++i) {
        const auto& o = objects[i];
        if (!o.present) continue;
        const double d = distance(pose, o);
        if (d >= best) continue;  // the bearing only of near objects
        const double bearing = std::remainder(std::atan2(o.y - pose.y, o.x - pose.x) - pose.heading, 2 * M_PI);
        if (std::fabs(bearing) < p_.attend_angle) best = d, current_ = static_cast<int>(i);
      }
      if (current_ >= 0) circling_ = 0, gripped_ = collected_ = false;
    }
    // the object the gripper closed on is the one attended to: if it is another than the open
    // encounter's (the robot left A, still within leave_distance, and grasped B), A ends here
    // and B's encounter starts, so the grip is credited to the object actually gripped; A itself
    // was not attended (mostly swept through the window in a turn) and is dropped unless
    // encounter.drop_switched is false (then it is booked as left without a grip)
    int gripping = w_.held_object();
    if (gripping < 0 && w_.observation().gripper > 200) gripping = w_.object_between_fingers();
    if (gripping >= 0 && gripping != current_) {
      if (current_ >= 0 && (gripped_ || !p_.drop_switched)) close();
      current_ = gripping, circling_ = 0, gripped_ = collected_ = false;
    }
    if (current_ >= 0 && gripping == current_) gripped_ = true;
    return current_;
  }
  void collected() {
    collected_ = true;
    close();
  }
  const std::vector<Encounter>& encounters() const { return done_; }
  int count_of(const std::string& kind) const {
    int n = 0;
    for (const auto& e : done_) n += e.kind == kind;
    return n;
  }

 private:
  static double distance(const world::Pose& p, const world::ObjectState& o) { return std::hypot(o.x - p.x, o.y - p.y); }
  void close() {
    const auto& o = w_.objects()[current_];
    Encounter e;
    e.index = static_cast<int>(done_.size()) + 1;
    e.kind_index = ++per_kind_[o.kind];
    e.step = w_.steps();
    e.object = current_;
    e.kind = w_.kinds()[o.kind].name;
    e.outcome = collected_ ? names_.collected : gripped_ ? names_.gripped : names_.neither;
    e.steps_around = circling_;
    done_.push_back(e);
    current_ = -1;
  }
  const RunParams& p_;
  const world::World& w_;
  Outcomes names_;
  std::vector<int> per_kind_;
  std::vector<Encounter> done_;
  int current_ = -1;
  long circling_ = 0;
  bool gripped_ = false, collected_ = false;
};

// objects.csv: where each object stands, at the start, once the robot has met 10 objects of each
// kind (the start of Fig 6's "after" window: collected objects have been put back elsewhere and
// others pushed, so the drawing shows what the robot then met), at the end of each [S] phase and
// at the end of the trial (where a trapped robot left them)
class Layout {
 public:
  Layout(const world::World& w, TrialResult& r) : w_(w), r_(r) { write(); }
  void after_encounter(const EncounterBook& book) {
    if (ten_each_) return;
    bool all = true;
    for (const auto& k : w_.kinds()) all = all && book.count_of(k.name) >= kFig6EachKind;
    if (all) ten_each_ = true, write();
  }
  void write() {
    if (w_.steps() == written_) return;  // one layout per step
    written_ = w_.steps();
    std::string& rows = r_.tables["objects.csv"];
    const auto& objects = w_.objects();
    for (std::size_t i = 0; i < objects.size(); ++i)
      if (objects[i].present)
        rows += fmt::format("{},{},{},{},{:.4f},{:.4f}\n", r_.index, w_.steps(), i, w_.kinds()[objects[i].kind].name,
                            objects[i].x, objects[i].y);
  }

 private:
  const world::World& w_;
  TrialResult& r_;
  bool ten_each_ = false;
  long written_ = -1;
};

void trajectory_row(const world::World& w, std::int64_t trial, long step, std::string& rows) {
  const auto pose = w.robot_pose();
  const auto& obs = w.observation();
  rows += fmt::format("{},{},{:.4f},{:.4f},{:.4f},{:.0f},{:.0f}\n", trial, step, pose.x, pose.y, pose.heading, obs.arm,
                      obs.gripper);
}

bool finite(const reentrant::Probe& p) {
  for (double x : {p.v1, p.v9, p.h1, p.h9, p.va2_inh, p.ha2_inh, p.value, p.V1H1, p.V9H9, p.H1V1, p.H9V9})
    if (!std::isfinite(x)) return false;
  return true;
}

std::string weight_row(std::int64_t trial, long step, int explored, const reentrant::Probe& p) {
  return fmt::format("{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n",
                     trial, step, explored, p.V1H1, p.V9H9, p.V1H9, p.V9H1, p.H1V1, p.H9V9, p.H1V9, p.H9V1,
                     p.V1_VA2inh, p.V9_VA2exc, p.H1_HA2inh, p.H9_HA2exc);
}

// Objects, start pose and respawns: the trial's own seed, or trial 0's with experiment.same_layout.
std::uint64_t layout_seed(const Experiment& e, const TrialResult& r) {
  return e.run.same_layout ? trial_seed(static_cast<std::uint64_t>(e.run.seed), 0) : r.seed;
}

void run_reentrant(const Experiment& e, TrialResult& r, const std::atomic<bool>& stop, std::atomic<long>& steps_done) {
  world::World w(e.world, e.objects, r.seed, layout_seed(e, r));
  Layout layout(w, r);
  reentrant::ReentrantModel model(controller_params(e), stream_seed(r.seed, 2));
  EncounterBook book(e.run, w, {"collected", "explored", "ignored"});
  std::string& trajectory = r.tables["trajectory.csv"];
  std::string& sync = r.tables["sync.csv"];
  std::string& weights = r.tables["weights.csv"];
  const auto window = static_cast<std::size_t>(e.run.sync_window);
  Window v1h1(window), v9h9(window), ha2(window), va2(window);
  int explored = 0;
  long step = 0, last_weight_step = 0;
  weights += weight_row(r.index, 0, 0, model.probe());
  for (; step < e.run.max_steps; ++step) {
    if (stop.load(std::memory_order_relaxed)) throw std::runtime_error("interrupted");
    const auto command = model.step(w.observation());
    w.step(command);
    steps_done.fetch_add(1, std::memory_order_relaxed);
    const auto& p = model.probe();
    if (!finite(p)) {
      r.status = "failed", r.reason = fmt::format("NaN in the maps at step {}", step + 1);
      break;
    }
    // book-keeping (ground truth: labels only)
    const std::size_t before = book.encounters().size();
    book.update();
    // collected: taken out of the gripper at once ([H]'s value signal is holding and
    // conductivity, not weight; with the one-step delay of Collector, 20 trials: the same 7 of
    // 14 claims, but one trial trapped at the step cap)
    if (w.held_object() >= 0 && w.held_object_lifted()) {
      w.take_held_object();
      book.collected();
    }
    if (book.encounters().size() > before) {
      layout.after_encounter(book);
      const auto& last = book.encounters().back();
      if (last.outcome != "ignored") {
        weights += weight_row(r.index, step + 1, ++explored, p);
        last_weight_step = step + 1;
      }
    }
    // synchronisation ([H] Figs 8, 9): products of mean area activities, sliding correlations
    v1h1.push(p.v1 * p.h1), v9h9.push(p.v9 * p.h9), ha2.push(p.ha2_inh), va2.push(p.va2_inh);
    if ((step + 1) % e.run.trajectory_every == 0) {
      trajectory_row(w, r.index, step + 1, trajectory);
      sync += fmt::format("{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", r.index, step + 1, v1h1.back(), v9h9.back(),
                          correlation(v1h1, v9h9), p.ha2_inh * p.va2_inh, correlation(ha2, va2));
    }
    if (book.count_of(e.run.stop_kind) >= e.run.stop_encounters) {
      ++step;
      break;
    }
  }
  // an encounter still open when the trial ends is unfinished: it has no outcome and is dropped
  r.steps = step;
  if (r.status == "ok" && book.count_of(e.run.stop_kind) < e.run.stop_encounters)
    r.status = "failed", r.reason = fmt::format("step cap {} reached", e.run.max_steps);
  if (step != last_weight_step) weights += weight_row(r.index, step, explored, model.probe());
  layout.write();
  r.encounters = book.encounters();
}


// [S] protocol: before (learning off) until `measure_encounters` of each kind, a learning phase
// of `learning_encounters`, then after (learning on) until `measure_encounters` of each kind.
void run_smm(const Experiment& e, TrialResult& r, const std::atomic<bool>& stop, std::atomic<long>& steps_done) {
  world::World w(e.world, e.objects, r.seed, layout_seed(e, r));
  w.set_camera(false);  // the IR-only [S] robot never reads the image (the camera was 1/8 of a step)
  Layout layout(w, r);
  smm::SmmModel model(e.smm, stream_seed(r.seed, 2));
  EncounterBook book(e.run, w, {"grasped", "grasped", "left"});
  Collector collector;
  std::string& trajectory = r.tables["trajectory.csv"];
  std::string& phases = r.tables["phases.csv"];
  std::string& smm_rows = r.tables["smm.csv"];
  const std::size_t kinds = e.objects.size();
  const char* phase_names[] = {"before", "learning", "after"};
  int phase = 0;
  std::vector<int> measured(kinds, 0);
  int learned = 0;
  std::vector<float> snapshot;  // SMM activation at the last circling step of the encounter
  snapshot.reserve(1024);
  int direction = 0;
  model.set_learning(false);
  long step = 0;
  for (; step < e.run.max_steps && phase < 3; ++step) {
    if (stop.load(std::memory_order_relaxed)) throw std::runtime_error("interrupted");
    w.step(model.step(w.observation()));
    steps_done.fetch_add(1, std::memory_order_relaxed);
    const auto& p = model.probe();
    if (!std::isfinite(p.q) || !std::isfinite(p.value)) {
      r.status = "failed", r.reason = fmt::format("NaN in the model at step {}", step + 1);
      break;
    }
    const std::size_t before = book.encounters().size();
    if (book.update() >= 0 && p.circling) {
      book.count_circling();
      snapshot.assign(p.activation, p.activation + p.units);
      direction = p.direction;
    }
    if (collector.take(w)) book.collected();  // [S] Fig 4: pegs removed from the gripper once grasped
    if ((step + 1) % e.run.trajectory_every == 0) trajectory_row(w, r.index, step + 1, trajectory);
    if (book.encounters().size() == before) continue;
    layout.after_encounter(book);
    // an encounter ended: label it with the phase and move through the protocol
    const auto& x = book.encounters().back();
    const std::size_t kind = static_cast<std::size_t>(w.objects()[x.object].kind);
    phases += fmt::format("{},{},{},{}\n", r.index, x.index, phase_names[phase], x.steps_around);
    if (phase != 1 && measured[kind] < e.run.measure_encounters && !snapshot.empty()) {
      smm_rows += fmt::format("{},{},{},{},{}", r.index, phase_names[phase], x.index, x.kind, direction);
      for (float a : snapshot) smm_rows += fmt::format(",{:.4g}", a);
      smm_rows += "\n";
    }
    snapshot.clear();
    if (phase == 1) {
      if (++learned >= e.run.learning_encounters) {
        phase = 2;
        std::fill(measured.begin(), measured.end(), 0);
        layout.write();
      }
      continue;
    }
    ++measured[kind];
    bool done = true;
    for (int m : measured) done = done && m >= e.run.measure_encounters;
    if (done) {
      ++phase;
      model.set_learning(true);
      if (phase == 1 && e.run.learning_encounters == 0) phase = 2;
      std::fill(measured.begin(), measured.end(), 0);
      layout.write();
    }
  }
  layout.write();
  r.steps = step;  // an encounter still open now is unfinished and dropped
  if (r.status == "ok" && phase < 3)
    r.status = "failed", r.reason = fmt::format("step cap {} reached in the {} phase", e.run.max_steps,
                                                phase_names[std::min(phase, 2)]);
  r.encounters = book.encounters();  // phases are labelled from phases.csv, as on resume
}

}  // namespace

void label_phases(TrialResult& r) {
  const auto it = r.tables.find("phases.csv");
  if (it == r.tables.end()) return;
  for (const auto& f : output::parse_csv(it->second)) {
    if (f.size() < 4) continue;
    const auto i = static_cast<std::size_t>(std::stoul(f[1])) - 1;
    if (i >= r.encounters.size()) continue;
    r.encounters[i].phase = f[2];
    r.encounters[i].steps_around = std::stol(f[3]);
  }
}

std::vector<TableSpec> trial_tables(const Experiment& e) {
  std::vector<TableSpec> t = {{"encounters.csv", "trial,seed,encounter,kind_index,step,object,kind,outcome"},
                              {"objects.csv", "trial,step,object,kind,x,y"},
                              {"trajectory.csv", "trial,step,x,y,heading,arm,gripper"}};
  if (e.run.model == "reentrant") {
    t.push_back({"sync.csv", "trial,step,v1h1,v9h9,corr_v1h1_v9h9,ha2va2_inh,corr_ha2va2_inh"});
    t.push_back({"weights.csv",
                 "trial,step,explored,V1H1,V9H9,V1H9,V9H1,H1V1,H9V9,H1V9,H9V1,V1_VA2inh,V9_VA2exc,H1_HA2inh,H9_HA2exc"});
  } else {
    t.push_back({"phases.csv", "trial,encounter,phase,steps_around"});
    std::string units;
    const int n = smm::SmmModel(e.smm, 0).probe().units;
    for (int u = 0; u < n; ++u) units += fmt::format(",u{}", u);
    t.push_back({"smm.csv", "trial,phase,encounter,kind,direction" + units});
  }
  return t;
}

TrialResult run_trial(const Experiment& e, std::int64_t index, const std::atomic<bool>& stop,
                      std::atomic<long>& steps_done) {
  TrialResult r;
  r.index = index;
  r.seed = trial_seed(static_cast<std::uint64_t>(e.run.seed), static_cast<std::uint64_t>(index));
  for (const auto& t : trial_tables(e)) r.tables[t.file];
  try {
    if (e.run.model == "reentrant")
      run_reentrant(e, r, stop, steps_done);
    else
      run_smm(e, r, stop, steps_done);
  } catch (const std::exception& ex) {
    if (stop.load()) throw;  // interrupted: the trial is unfinished, not failed
    r.status = "failed";
    r.reason = ex.what();
  }
  std::string& enc = r.tables["encounters.csv"];
  for (const auto& x : r.encounters)
    enc += fmt::format("{},{},{},{},{},{},{},{}\n", r.index, r.seed, x.index, x.kind_index, x.step, x.object, x.kind,
                       x.outcome);
  label_phases(r);
  return r;
}

}  // namespace categorize::experiment
