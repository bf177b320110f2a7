// tests/smm/encounter_score.h: dev scoring of encounters for the [S] closed-loop checks (the real
// scoring belongs to the experiment harness). An encounter with a peg starts when the body comes
// within `near` of its surface and ends beyond `far`; it counts the steps the model reports
// circling and whether a grasp attempt (Probe::grasping rising) happened.
#pragma once
#include "models/smm/smm_model.h"

#include <fmt/format.h>

#include <array>
#include <string>

namespace categorize::smm::dev {

struct KindScore {
  int encounters = 0;
  long circling_steps = 0;
  int grasps = 0;
  double mean_steps() const { return encounters ? static_cast<double>(circling_steps) / encounters : 0.0; }
};

class EncounterScore {
 public:
  double near = 0.02, far = 0.06;   // m, body surface to peg surface
  std::array<KindScore, 2> kind{};  // index = ground-truth kind (scoring only)

  // peg = nearest peg index or -1, gap = its surface gap, kind_of = its kind (0/1)
  void observe(const Probe& probe, int peg, double gap, int kind_of) {
    if (current_ < 0 && peg >= 0 && gap < near) {
      current_ = peg;
      current_kind_ = kind_of;
      steps_ = 0;
      grasped_ = false;
    }
    if (current_ < 0) return;
    if (probe.circling) ++steps_;
    if (probe.grasping && !was_grasping_) grasped_ = true;
    was_grasping_ = probe.grasping;
    if (peg != current_ || gap > far) {
      if (!probe.grasping) close();
    }
  }
  void close() {
    if (current_ < 0) return;
    KindScore& k = kind[current_kind_];
    ++k.encounters;
    k.circling_steps += steps_;
    k.grasps += grasped_ ? 1 : 0;
    current_ = -1;
  }
  std::string table(const char* names[2]) const {
    std::string s;
    for (int i = 0; i < 2; ++i)
      s += fmt::format("  {:5}: encounters {:4}  mean circling steps {:6.1f}  grasps {:4} ({:.0f}%)\n", names[i],
                       kind[i].encounters, kind[i].mean_steps(), kind[i].grasps,
                       kind[i].encounters ? 100.0 * kind[i].grasps / kind[i].encounters : 0.0);
    return s;
  }

 private:
  int current_ = -1, current_kind_ = 0, steps_ = 0;
  bool grasped_ = false, was_grasping_ = false;
};

}  // namespace categorize::smm::dev
