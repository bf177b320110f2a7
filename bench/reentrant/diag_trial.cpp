// bench/reentrant/diag_trial.cpp: developer diagnostic of the [H] controller in the ODE world.
// Runs one trial with the harness's encounter definition (attend 0.09 m / 0.6 rad, leave 0.14 m, a
// grip credited to the gripped object, as EncounterBook in src/experiment/trial.cpp) and prints
// one line per encounter with what the robot's sensors and maps did during it. Ground truth is
// used for the log only.
//   reentrant_diag SEED STEPS [model.key=value | world key=value (camera.horizon_row=10) ...] [base=1] [attend=0.09] [angle=0.6] [leave=0.14] [drop_switched=1] [every=N]
//                  [near=T] (the objects near the robot at step T, a snapshot in /tmp/near_T) [pgm=T0,T1]  (camera images of steps T0..T1 to /tmp/cam_T.pgm)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/random.h"
#include "models/reentrant/model.h"
#include "world/world.h"

using namespace categorize;

namespace {
struct Stats {
  int object = -1, kind = 0;
  long start = 0, steps = 0;
  double min_d = 1e9, max_ir = 0, max_low = 0, max_grip = 0, max_bar = 0, max_va1 = -1e9, min_va1 = 1e9;
  double va2i = 0, ha2i = 0, va2e = 0, ha2e = 0, fr = 0, value = 0;
  double v1_app = 0, v9_app = 0, h1_app = 0, h9_app = 0, gate_app = 0;
  double v1_hold = 0, v9_hold = 0, h1_hold = 0, h9_hold = 0;
  int n_app = 0, n_hold = 0, touched_steps = 0;
  bool gripped = false, collected = false;
};
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: reentrant_diag SEED STEPS [model.key=value | world key=value ...] [base=S] [every=N] [near=T] ...\n");
    return 2;
  }
  const std::uint64_t seed = std::strtoull(argv[1], nullptr, 10);
  const long steps = std::atol(argv[2]);
  double attend = 0.09, angle = 0.6, leave = 0.14;
  bool drop_switched = true;  // encounter.drop_switched
  long every = 0, pgm0 = -1, pgm1 = -1, near_at = -1;
  std::uint64_t base = 1;  // the run's base seed: SEED is the trial index within it
  reentrant::ReentrantParams p = reentrant::default_reentrant_params();
  world::WorldParams wp = world::default_world_params();
  for (int i = 3; i < argc; ++i) {
    std::string a = argv[i];
    const auto eq = a.find('=');
    if (eq == std::string::npos) continue;
    const std::string k = a.substr(0, eq), v = a.substr(eq + 1);
    if (k == "attend") { attend = std::atof(v.c_str()); continue; }
    if (k == "angle") { angle = std::atof(v.c_str()); continue; }
    if (k == "leave") { leave = std::atof(v.c_str()); continue; }
    if (k == "drop_switched") { drop_switched = v != "0"; continue; }
    if (k == "every") { every = std::atol(v.c_str()); continue; }
    if (k == "base") { base = std::strtoull(v.c_str(), nullptr, 10); continue; }
    if (k == "near") { near_at = std::atol(v.c_str()); continue; }
    if (k == "pgm") { std::sscanf(v.c_str(), "%ld,%ld", &pgm0, &pgm1); continue; }
    // model.* keys, or world keys (camera.*, physics.*, ...)
    const auto& world_table = world::world_param_table();
    const auto* spec = reentrant::reentrant_param_table().find(k);
    const bool of_world = !spec && (spec = world_table.find(k));
    if (!spec) { std::fprintf(stderr, "unknown %s\n", k.c_str()); return 2; }
    Value val;
    if (spec->kind == Kind::boolean) val = (v == "true");
    else if (spec->kind == Kind::integer) val = static_cast<std::int64_t>(std::atol(v.c_str()));
    else val = std::atof(v.c_str());
    const auto problem = of_world ? world_table.set(wp, k, val) : reentrant::reentrant_param_table().set(p, k, val);
    if (!problem.empty()) { std::fprintf(stderr, "%s: %s\n", k.c_str(), problem.c_str()); return 2; }
  }
  p.horizon_row = wp.camera_horizon_row;  // as the harness (experiment::controller_params)
  world::OdeLibrary ode;
  const std::uint64_t trial_seed_v = trial_seed(base, seed);
  world::World w(wp, world::default_objects_h(), trial_seed_v);
  reentrant::ReentrantModel m(p, stream_seed(trial_seed_v, 2));
  const auto& kinds = w.kinds();
  Stats s;
  int cur = -1;
  int per_kind_count[2] = {0, 0};
  auto close = [&](long t) {
    const char* out = s.collected ? "collected" : s.gripped ? "explored" : "ignored";
    ++per_kind_count[s.kind];
    const auto& q = m.probe();
    std::printf(
        "%6ld %-10s #%d %-9s len %4ld mind %.3f ir %4.0f low %.2f grip %3.0f bar %3.0f va1 %+.2f/%+.2f va2i %.2f va2e %.2f "
        "ha2i %.2f ha2e %.2f fr %.2f val %.1f | app v1 %.2f v9 %.2f h1 %.2f h9 %.2f gate %.2f | hold v1 %.2f v9 %.2f h1 %.2f "
        "h9 %.2f n %d | V1i %.3f V9e %.3f H1i %.3f H9e %.3f\n",
        t, kinds[s.kind].name.c_str(), per_kind_count[s.kind], out, s.steps, s.min_d, s.max_ir, s.max_low, s.max_grip,
        s.max_bar, s.min_va1, s.max_va1, s.va2i, s.va2e, s.ha2i, s.ha2e, s.fr, s.value,
        s.n_app ? s.v1_app / s.n_app : 0, s.n_app ? s.v9_app / s.n_app : 0, s.n_app ? s.h1_app / s.n_app : 0,
        s.n_app ? s.h9_app / s.n_app : 0, s.n_app ? s.gate_app / s.n_app : 0, s.n_hold ? s.v1_hold / s.n_hold : 0,
        s.n_hold ? s.v9_hold / s.n_hold : 0, s.n_hold ? s.h1_hold / s.n_hold : 0, s.n_hold ? s.h9_hold / s.n_hold : 0,
        s.n_hold, q.V1_VA2inh, q.V9_VA2exc, q.H1_HA2inh, q.H9_HA2exc);
    cur = -1;
  };
  double sum_v1h1 = 0, sum_v9h9 = 0;
  int mismatch = 0;
  long n_sync = 0;
  for (long t = 0; t < steps; ++t) {
    if (t >= pgm0 && t <= pgm1) {  // the image the model sees this step (eye in the every= lines)
      const auto& img = w.observation().camera;
      if (FILE* f = std::fopen(("/tmp/cam_" + std::to_string(t) + ".pgm").c_str(), "wb")) {
        std::fprintf(f, "P5\n%d %d\n255\n", robot::kCameraWidth, robot::kCameraHeight);
        std::fwrite(img.data(), 1, img.size(), f);
        std::fclose(f);
      }
    }
    const auto c = m.step(w.observation());
    w.step(c);
    const auto pose = w.robot_pose();
    const auto& o = w.observation();
    const auto& q = m.probe();
    sum_v1h1 += q.v1 * q.h1, sum_v9h9 += q.v9 * q.h9, ++n_sync;
    if (cur >= 0) {
      const auto& ob = w.objects()[cur];
      if (!ob.present || std::hypot(ob.x - pose.x, ob.y - pose.y) > leave) close(t);
    }
    if (cur < 0) {
      double best = attend;
      for (std::size_t i = 0; i < w.objects().size(); ++i) {
        const auto& ob = w.objects()[i];
        if (!ob.present) continue;
        const double d = std::hypot(ob.x - pose.x, ob.y - pose.y);
        const double b = std::remainder(std::atan2(ob.y - pose.y, ob.x - pose.x) - pose.heading, 2 * M_PI);
        if (d < best && std::fabs(b) < angle) best = d, cur = static_cast<int>(i);
      }
      if (cur >= 0) s = Stats{}, s.object = cur, s.kind = w.objects()[cur].kind, s.start = t;
    }
    {  // as EncounterBook: a grip on another object than the open encounter's ends it and starts its own
      int gripping = w.held_object();
      if (gripping < 0 && o.gripper > 200) gripping = w.object_between_fingers();
      if (gripping >= 0 && gripping != cur) {
        if (cur >= 0 && (s.gripped || !drop_switched)) close(t);  // else dropped (encounter.drop_switched)
        cur = gripping, s = Stats{}, s.object = cur, s.kind = w.objects()[cur].kind, s.start = t;
      }
    }
    if (cur >= 0) {
      const auto& ob = w.objects()[cur];
      ++s.steps;
      s.min_d = std::min(s.min_d, std::hypot(ob.x - pose.x, ob.y - pose.y));
      s.max_ir = std::max({s.max_ir, o.ir[1], o.ir[2], o.ir[3], o.ir[4]});
      s.max_low = std::max(s.max_low, q.arm_drive);
      s.max_grip = std::max(s.max_grip, o.gripper);
      s.max_bar = std::max(s.max_bar, o.barrier);
      s.max_va1 = std::max(s.max_va1, q.va1_peak), s.min_va1 = std::min(s.min_va1, q.va1_peak);
      s.va2i = std::max(s.va2i, q.va2_inh), s.va2e = std::max(s.va2e, q.va2_exc);
      s.ha2i = std::max(s.ha2i, q.ha2_inh), s.ha2e = std::max(s.ha2e, q.ha2_exc);
      s.fr = std::max(s.fr, q.frustration);
      s.value += q.value;
      if (o.barrier > 128) {
        s.v1_hold += q.v1, s.v9_hold += q.v9, s.h1_hold += q.h1, s.h9_hold += q.h9, ++s.n_hold;
      } else {
        s.v1_app += q.v1, s.v9_app += q.v9, s.h1_app += q.h1, s.h9_app += q.h9, s.gate_app += q.fovea_gate, ++s.n_app;
      }
      if (w.held_object() == cur || (w.object_between_fingers() == cur && o.gripper > 200)) s.gripped = true;
    }
    if (every < 0 && t % (-every) == 0)
      std::printf("  %6ld ir %4.0f %4.0f %4.0f %4.0f %4.0f %4.0f arm %3.0f grip %3.0f bar %3.0f fr %.2f va1 %+.2f h %.2f val %.2f cmd %+.3f %+.3f arm %3.0f grip %3.0f cur %d held %d tilt %.3f pose %.3f %.3f %.2f\n",
                  t, o.ir[0], o.ir[1], o.ir[2], o.ir[3], o.ir[4], o.ir[5], o.arm, o.gripper, o.barrier, q.frustration,
                  q.va1_peak, std::max(q.h1, q.h9), q.value, c.wheel_speed[0], c.wheel_speed[1], c.arm, c.gripper, cur,
                  w.held_object(), w.robot_tilt(), pose.x, pose.y, pose.heading);
    if (every > 0 && t % every == 0)
      std::printf("  %6ld pose %.3f %.3f %.2f ir %4.0f %4.0f %4.0f %4.0f arm %3.0f grip %3.0f bar %3.0f cond %3.0f | tex %.2f "
                  "gate %.2f v1 %.2f v9 %.2f h1 %.2f h9 %.2f va1 %+.2f va2i %.2f ha2i %.2f front %.2f fr %.2f val %.2f | cmd "
                  "%.3f %.3f meas %.3f %.3f arm %.0f grip %.0f eye %d %d cur %d held %d btw %d z %.4f\n",
                  t, pose.x, pose.y, pose.heading, o.ir[1], o.ir[2], o.ir[3], o.ir[4], o.arm, o.gripper, o.barrier,
                  o.conductivity, q.texture, q.fovea_gate, q.v1, q.v9, q.h1, q.h9, q.va1_peak, q.va2_inh, q.ha2_inh,
                  q.ha1_front, q.frustration, q.value, c.wheel_speed[0], c.wheel_speed[1], o.wheel_speed[0], o.wheel_speed[1], c.arm, c.gripper, c.eye[0],
                  c.eye[1], cur, w.held_object(), w.object_between_fingers(), w.held_object() >= 0 ? w.objects()[w.held_object()].z : 0.0);
    if (t == near_at) {  // the objects within 10 cm of the robot, in its frame
      std::printf("  near at %ld: robot %.4f %.4f heading %.3f tilt %.3f (snapshot in /tmp/near_%ld)\n", t, pose.x, pose.y,
                  pose.heading, w.robot_tilt(), t);
      world::write_snapshot(w, "/tmp/near_" + std::to_string(t));
      for (std::size_t i = 0; i < w.objects().size(); ++i) {
        const auto& ob = w.objects()[i];
        const double d = std::hypot(ob.x - pose.x, ob.y - pose.y);
        if (!ob.present || d > 0.1) continue;
        const double b = std::remainder(std::atan2(ob.y - pose.y, ob.x - pose.x) - pose.heading, 2 * M_PI);
        std::printf("    object %zu %-10s at %.4f %.4f z %.4f %s: %.1f mm from the centre, bearing %+.0f deg\n", i,
                    kinds[ob.kind].name.c_str(), ob.x, ob.y, ob.z, ob.upright ? "upright" : "TOPPLED", d * 1000,
                    b * 180 / M_PI);
      }
    }
    if (w.held_object() >= 0 && w.held_object_lifted()) {
      // as the harness: the encounter under way ends "collected", whichever object was lifted
      if (cur >= 0 && cur != w.held_object()) {
        ++mismatch;
        const auto& a = w.objects()[cur];
        const auto& b = w.objects()[w.held_object()];
        std::printf("  mismatch at %ld: encounter object %d (%s, %.3f m from the robot) but lifted %d (%s), %.3f m apart; encounter began at %ld\n",
                    t, cur, kinds[a.kind].name.c_str(), std::hypot(a.x - pose.x, a.y - pose.y), w.held_object(),
                    kinds[b.kind].name.c_str(), std::hypot(a.x - b.x, a.y - b.y), s.start);
      }
      if (cur >= 0) s.collected = true, s.gripped = true;
      w.take_held_object();
      if (cur >= 0) close(t);
    }
    if (per_kind_count[1] >= 40) break;
  }
  const auto& q = m.probe();
  std::printf("collected while another object's encounter was under way: %d\n", mismatch);
  std::printf("mean v1h1 %.4f v9h9 %.4f | V1H1 %.4f V9H9 %.4f V1H9 %.4f V9H1 %.4f H1V1 %.4f H9V9 %.4f H1V9 %.4f H9V1 %.4f\n",
              sum_v1h1 / n_sync, sum_v9h9 / n_sync, q.V1H1, q.V9H9, q.V1H9, q.V9H1, q.H1V1, q.H9V9, q.H1V9, q.H9V1);
  return 0;
}
