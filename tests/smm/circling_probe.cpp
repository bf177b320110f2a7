// tests/smm/circling_probe.cpp: development probe (not a test). Puts the robot beside one 1.5 cm or
// 3 cm peg in the ODE world and lets the [S] model move along it; prints, per peg size and side,
// the statistics of what the SMM is fed while circling: angular velocity omega = s_l - s_r (mean,
// sd, mean |step-to-step change|), the IR readings, the radius of the path (ground truth, for the
// printout only), and with the bias on the number of steps until the grasp movement starts.
// Usage: smm_circling_probe [steps=400] [bias=0|1] [key=value ...]   (model.* keys without prefix)
#include "models/smm/smm_model.h"
#include "world/world.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace categorize;
using namespace categorize::smm;

int main(int argc, char** argv) {
  world::OdeLibrary lib;
  const int steps = argc > 1 ? std::atoi(argv[1]) : 400;
  const bool bias = argc > 2 ? std::atoi(argv[2]) != 0 : false;
  auto table = smm_param_table();
  SmmParams base = table.defaults();
  world::WorldParams wp = world::default_world_params();
  for (int i = 3; i < argc; ++i) {
    std::string kv = argv[i];
    const auto eq = kv.find('=');
    const std::string k = kv.substr(0, eq), v = kv.substr(eq + 1);
    if (k == "ir_cone") wp.ir_cone = std::stod(v);
    else if (k == "ir_noise_sd") wp.ir_noise_sd = std::stod(v);
    else {
      const ParamSpec* spec = table.find("model." + k);
      if (!spec) { std::fprintf(stderr, "unknown key %s\n", k.c_str()); return 2; }
      const double x = std::stod(v);
      const Value val = spec->kind == Kind::integer ? Value{static_cast<std::int64_t>(x)} : Value{x};
      const std::string err = table.set(base, "model." + k, val);
      if (!err.empty()) { std::fprintf(stderr, "%s: %s\n", k.c_str(), err.c_str()); return 2; }
    }
  }
  if (!bias) base.bias_rate = 0;
  const char* tr = std::getenv("SMM_PROBE_TRACE");  // "small|large,L|R"
  const bool trace = tr != nullptr;
  const int trace_kind = trace && std::string(tr).rfind("large", 0) == 0 ? 1 : 0;
  const int trace_side = trace && std::string(tr).find(",R") != std::string::npos ? -1 : 1;
  for (int kind = 0; kind < 2; ++kind) {
    for (int side : {+1, -1}) {
      for (int seed : {7, 8}) {
        auto kinds = world::default_objects_s();
        kinds[0].count = kind == 0 ? 1 : 0;
        kinds[1].count = kind == 1 ? 1 : 0;
        if (kinds[0].count == 0) kinds.erase(kinds.begin()); else kinds.pop_back();
        world::World w(wp, kinds, seed);
        const double r = 0.5 * kinds[0].diameter;
        w.place_object(0, 0.5, 0.5);
        w.place_robot({0.5, 0.5 - side * (0.0275 + r + 0.015), 0.0});
        SmmModel m(base, 3 + seed);
        m.set_learning(false);
        double so = 0, so2 = 0, sdo = 0, last_o = 0, srad = 0, srad2 = 0;
        double ir[8]{};
        long n = 0;
        int first_grasp = -1, on = 0, contact_breaks = 0;
        bool was = false;
        std::string phases;
        int last_phase = 0;
        for (int t = 0; t < steps; ++t) {
          const robot::Observation& o = w.observation();
          const robot::Command c = m.step(o);
          const auto& pr = m.probe();
          if (pr.circling) {
            const double om = c.wheel_speed[0] - c.wheel_speed[1];
            so += om, so2 += om * om;
            if (n > 0) sdo += std::fabs(om - last_o);
            last_o = om;
            const auto pose = w.robot_pose();
            const double rad = std::hypot(pose.x - w.objects()[0].x, pose.y - w.objects()[0].y);
            srad += rad, srad2 += rad * rad;
            for (int i = 0; i < 8; ++i) ir[i] += o.ir[i];
            ++n;
          }
          if (was && !pr.circling && pr.phase == 0) ++contact_breaks;
          was = pr.circling;
          if (std::max(o.ir[side > 0 ? 0 : 5], o.ir[side > 0 ? 1 : 4]) > 20) ++on;
          if (first_grasp < 0 && pr.phase != 0) first_grasp = t;
          if (pr.phase != last_phase) { if (phases.size() < 60) phases += std::to_string(pr.phase); last_phase = pr.phase; }
          if (trace && kind == trace_kind && side == trace_side && seed == 7) {
            const auto pose = w.robot_pose();
            std::printf("t %3d ir %4.0f %4.0f %4.0f %4.0f %4.0f %4.0f | cL %.2f cR %.2f | om %+.4f turn %+.4f avoid %+.4f | R %.1f q %.2f ph %d\n", t,
                        o.ir[0], o.ir[1], o.ir[2], o.ir[3], o.ir[4], o.ir[5], pr.direction > 0 ? 1.0 : 0.0,
                        pr.direction < 0 ? 1.0 : 0.0, c.wheel_speed[0] - c.wheel_speed[1],
                        m.outputs().turn.right - m.outputs().turn.left, m.outputs().avoid.right - m.outputs().avoid.left,
                        1000 * std::hypot(pose.x - w.objects()[0].x, pose.y - w.objects()[0].y), pr.q, pr.phase);
          }
          w.step(c);
        }
        const double N = std::max<long>(n, 1);
        const double mo = so / N, mr = srad / N;
        std::printf("%s %s seed %d: circ %ld/%d on %d breaks %d | omega mean %+.4f sd %.4f |d| %.4f | R %.1f mm (sd %.1f) "
                    "v/R*b %.4f | IR",
                    kind ? "large" : "small", side > 0 ? "L" : "R", seed, n, steps, on, contact_breaks, mo,
                    std::sqrt(std::max(0.0, so2 / N - mo * mo)), sdo / std::max(1.0, N - 1), 1000 * mr,
                    1000 * std::sqrt(std::max(0.0, srad2 / N - mr * mr)), 0.04 / mr * 0.053);
        for (int i = 0; i < 8; ++i) std::printf(" %4.0f", ir[i] / N);
        std::printf(" | grasp at %d phases %s\n", first_grasp, phases.c_str());
      }
    }
  }
}
