// src/experiment/summary.cpp
#include "experiment/summary.h"

#include <fmt/format.h>

#include <cmath>

#include "core/stats.h"
#include "output/files.h"

namespace categorize::experiment {

namespace {

bool gripped(const Encounter& x) { return x.outcome == "explored" || x.outcome == "collected" || x.outcome == "grasped"; }

std::vector<const Encounter*> of_kind(const TrialResult& t, const std::string& kind) {
  std::vector<const Encounter*> v;
  for (const auto& x : t.encounters)
    if (x.kind == kind) v.push_back(&x);
  return v;
}

std::string other_kind(const Experiment& e) {
  for (const auto& k : e.objects)
    if (k.name != e.run.stop_kind) return k.name;
  return "";
}

}  // namespace

std::string describe_size(const Experiment& e) {
  if (e.run.model != "reentrant") return "";
  reentrant::ReentrantModel m(e.reentrant, 0);
  return fmt::format("# [H] architecture: {} units, {} connections (paper: about 2000 and 140000)\n", m.unit_count(),
                     m.connection_count());
}

std::string cumulative_csv(const Experiment& e, const std::vector<TrialResult>& trials) {
  std::string out = "plain_encounter,explored_mean,explored_sd,ignored_mean,ignored_sd\n";
  for (int k = 1; k <= e.run.stop_encounters; ++k) {
    std::vector<double> explored, ignored;
    for (const auto& t : trials) {
      const auto v = of_kind(t, e.run.stop_kind);
      if (static_cast<int>(v.size()) < k) continue;
      int ex = 0;
      for (int i = 0; i < k; ++i) ex += gripped(*v[i]);
      explored.push_back(ex);
      ignored.push_back(k - ex);
    }
    if (explored.empty()) break;  // no trial got this far: no row (not a row of zeros)
    const auto a = mean_sd(explored), b = mean_sd(ignored);
    out += fmt::format("{},{:.6g},{:.6g},{:.6g},{:.6g}\n", k, a.mean, a.sd, b.mean, b.sd);
  }
  return out;
}

namespace {
// per trial: {steps_around mean, grasped count} of the measured encounters of `kind` in `phase`
std::pair<double, double> phase_measure(const Experiment& e, const TrialResult& t, const std::string& kind,
                                        const std::string& phase) {
  double steps = 0;
  int n = 0, grasped = 0;
  for (const auto& x : t.encounters) {
    if (x.kind != kind || x.phase != phase || n >= e.run.measure_encounters) continue;
    ++n;
    steps += static_cast<double>(x.steps_around);
    grasped += x.outcome == "grasped";
  }
  return {n ? steps / n : 0.0, grasped};
}
}  // namespace

std::string table1_csv(const Experiment& e, const std::vector<TrialResult>& trials) {
  std::string out = "measure,peg,phase,mean,sd\n";
  for (const char* measure : {"steps_around", "grasped"})
    for (const char* peg : {"large", "small"})
      for (const char* phase : {"before", "after"}) {
        std::vector<double> v;
        for (const auto& t : trials) {
          if (t.status != "ok") continue;
          const auto m = phase_measure(e, t, peg, phase);
          v.push_back(std::string(measure) == "grasped" ? m.second : m.first);
        }
        if (v.empty()) continue;  // no trial finished its protocol: no row
        const auto s = mean_sd(v);
        out += fmt::format("{},{},{},{:.6g},{:.6g}\n", measure, peg, phase, s.mean, s.sd);
      }
  return out;
}

std::string trials_csv(const Experiment& e, const std::vector<TrialResult>& trials) {
  static const char* outcomes_h[] = {"explored", "collected", "ignored"};
  static const char* outcomes_s[] = {"grasped", "left"};
  const bool h = e.run.model == "reentrant";
  std::string out = "trial,seed,steps,status,reason";
  for (const auto& k : e.objects) {
    if (h)
      for (const char* o : outcomes_h) out += fmt::format(",{}_{}", k.name, o);
    else
      for (const char* o : outcomes_s) out += fmt::format(",{}_{}", k.name, o);
  }
  out += "\n";
  for (const auto& t : trials) {
    out += fmt::format("{},{},{},{},{}", t.index, t.seed, t.steps, t.status, output::csv_quote(t.reason));
    for (const auto& k : e.objects) {
      auto count = [&](const char* outcome) {
        int n = 0;
        for (const auto& x : t.encounters) n += x.kind == k.name && x.outcome == outcome;
        return n;
      };
      if (h)
        for (const char* o : outcomes_h) out += fmt::format(",{}", count(o));
      else
        for (const char* o : outcomes_s) out += fmt::format(",{}", count(o));
    }
    out += "\n";
  }
  return out;
}

std::vector<Encounter> parse_encounters(const std::string& rows) {
  std::vector<Encounter> v;
  for (const auto& f : output::parse_csv(rows)) {
    if (f.size() < 8) continue;
    Encounter x;
    x.index = std::stoi(f[2]);
    x.kind_index = std::stoi(f[3]);
    x.step = std::stol(f[4]);
    x.object = std::stoi(f[5]);
    x.kind = f[6];
    x.outcome = f[7];
    v.push_back(x);
  }
  return v;
}

std::string headline(const Experiment& e, const std::vector<TrialResult>& trials) {
  int failed = 0;
  std::vector<double> steps;
  for (const auto& t : trials) failed += t.status != "ok", steps.push_back(t.steps);
  const auto s = mean_sd(steps);
  std::string out = fmt::format("{} trials ({} failed), {:.0f} steps per trial on average ({:.0f} s simulated)\n",
                                trials.size(), failed, s.mean, s.mean * e.world.control_dt);
  if (e.run.model != "reentrant") {
    // [S] Table 1 headline
    if (failed == static_cast<int>(trials.size())) return out + "  no trial finished its protocol: no Table 1\n";
    for (const char* peg : {"large", "small"}) {
      std::vector<double> sb, sa, gb, ga;
      for (const auto& t : trials) {
        if (t.status != "ok") continue;
        const auto b = phase_measure(e, t, peg, "before"), a = phase_measure(e, t, peg, "after");
        sb.push_back(b.first), gb.push_back(b.second), sa.push_back(a.first), ga.push_back(a.second);
      }
      out += fmt::format("  {} pegs: steps around {:.1f} -> {:.1f}, grasped {:.1f} -> {:.1f} of {} (before -> after)\n",
                         peg, mean_sd(sb).mean, mean_sd(sa).mean, mean_sd(gb).mean, mean_sd(ga).mean,
                         e.run.measure_encounters);
    }
    out += "  paper: large 41.3 -> 14.6 steps, 18.2 -> 1.6 grasped; small 39.1 -> 12.3 steps, 18.7 -> 19.2 grasped\n";
    return out;
  }
  // [H] Fig 7 and Fig 6 headline figures
  std::vector<double> first5, first_ignore, late, collected, plain_collected;
  for (const auto& t : trials) {
    const auto plain = of_kind(t, e.run.stop_kind);
    int ex5 = 0, n5 = 0, late_ex = 0, late_n = 0, first = 0;
    for (std::size_t i = 0; i < plain.size(); ++i) {
      if (i < 5) ex5 += gripped(*plain[i]), ++n5;
      if (i >= 12) late_ex += gripped(*plain[i]), ++late_n;
      if (!first && !gripped(*plain[i])) first = static_cast<int>(i) + 1;
    }
    if (n5) first5.push_back(100.0 * ex5 / n5);
    if (first) first_ignore.push_back(first);
    if (late_n) late.push_back(100.0 * late_ex / late_n);
    int pc = 0, pn = 0;
    for (std::size_t i = 10; i < plain.size(); ++i) pc += plain[i]->outcome == "collected", ++pn;
    if (pn) plain_collected.push_back(100.0 * pc / pn);
    const auto cond = of_kind(t, other_kind(e));
    int c = 0, cn = 0;
    for (std::size_t i = 10; i < cond.size(); ++i) c += cond[i]->outcome == "collected", ++cn;
    if (cn) collected.push_back(100.0 * c / cn);
  }
  // a share no trial had encounters for is "no data", not 0 %
  auto pct = [](const std::vector<double>& v) {
    return v.empty() ? std::string("no data") : fmt::format("{:.0f} %", mean_sd(v).mean);
  };
  out += fmt::format("  {} encounters 1-5 explored: {} (paper: all)\n", e.run.stop_kind, pct(first5));
  if (first_ignore.empty())
    out += fmt::format("  first {} encounter ignored: none in {} trials (paper: about #6)\n", e.run.stop_kind,
                       trials.size());
  else
    out += fmt::format("  first {} encounter ignored: #{:.1f} on average, {} of {} trials (paper: about #6)\n",
                       e.run.stop_kind, mean_sd(first_ignore).mean, first_ignore.size(), trials.size());
  out += fmt::format("  {} encounters 13+ explored: {} (paper: only from sensor errors)\n", e.run.stop_kind, pct(late));
  out += fmt::format("  {} encounters 11+ collected: {} (paper: grasped without exploring)\n", other_kind(e),
                     pct(collected));
  out += fmt::format("  {} encounters 11+ collected: {} (paper: none, they are explored and released)\n",
                     e.run.stop_kind, pct(plain_collected));
  return out;
}

}  // namespace categorize::experiment
