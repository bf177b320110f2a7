// src/report/claims.cpp
#include "report/claims.h"

#include "core/stats.h"
#include "experiment/trial.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace categorize::report {

namespace {

// mean (sd), n with the given digits
struct Stat : MeanSd {
  std::string text(int digits = 2) const {
    if (n == 0) return "no data (n=0)";
    return fmt::format("{:.{}f} ({:.{}f}), n={}", mean, digits, sd, digits, n);
  }
};
Stat stat(const std::vector<double>& x) { return {mean_sd(x)}; }

bool gripped(const std::string& outcome) { return outcome == "explored" || outcome == "collected"; }

// rows of a table grouped by trial, in order
std::map<long, std::vector<std::size_t>> by_trial(const Table& t) {
  std::map<long, std::vector<std::size_t>> m;
  for (std::size_t i = 0; i < t.rows.size(); ++i) m[static_cast<long>(t.number(i, "trial"))].push_back(i);
  return m;
}

void h_claims(const RunData& run, std::vector<Claim>& out) {
  const auto& e = run.experiment;
  const std::string plain = e.run.stop_kind;
  std::string other;
  for (const auto& k : e.objects)
    if (k.name != plain) other = k.name;
  const auto& enc = run.table("encounters.csv");
  const int kind = enc.column("kind"), outcome = enc.column("outcome");
  std::vector<double> first5, first_ignore, late, collected, ignored40;
  for (const auto& [trial, rows] : by_trial(enc)) {
    std::vector<std::string> p, c;
    for (auto i : rows) (enc.rows[i][kind] == plain ? p : c).push_back(enc.rows[i][outcome]);
    int ex5 = 0, first = 0, late_ex = 0, late_n = 0, ign = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (i < 5) ex5 += gripped(p[i]);
      if (i >= 12 && i < 40) late_ex += gripped(p[i]), ++late_n;
      if (i < 40) ign += !gripped(p[i]);
      if (!first && !gripped(p[i])) first = static_cast<int>(i) + 1;
    }
    if (p.size() >= 5) first5.push_back(100.0 * ex5 / 5);
    first_ignore.push_back(first ? first : static_cast<double>(p.size()) + 1);
    if (late_n) late.push_back(100.0 * late_ex / late_n);
    if (p.size() >= 40) ignored40.push_back(ign);
    // Fig 6: after 10 encounters of each kind, conductive encounters end collected
    int ten_each_at = -1, seen_p = 0, seen_c = 0;
    for (std::size_t j = 0; j < rows.size(); ++j) {
      (enc.rows[rows[j]][kind] == plain ? seen_p : seen_c)++;
      if (seen_p >= experiment::kFig6EachKind && seen_c >= experiment::kFig6EachKind) {
        ten_each_at = static_cast<int>(j);
        break;
      }
    }
    if (ten_each_at >= 0) {
      int col = 0, n = 0;
      for (std::size_t j = static_cast<std::size_t>(ten_each_at) + 1; j < rows.size(); ++j)
        if (enc.rows[rows[j]][kind] == other) col += enc.rows[rows[j]][outcome] == "collected", ++n;
      if (n) collected.push_back(100.0 * col / n);
    }
  }
  auto add = [&](std::string fig, std::string what, std::string paper, const Stat& s, bool holds, int digits = 2,
                 const std::string& note = "") {
    out.push_back({std::move(fig), std::move(what), std::move(paper), s.text(digits) + note, holds && s.n > 0});
  };
  const auto s5 = stat(first5), sfi = stat(first_ignore), sl = stat(late), s40 = stat(ignored40), sc = stat(collected);
  add("Fig 7", "first 5 plain encounters explored >= 90 %", "100 %", s5, s5.mean >= 90, 1);
  add("Fig 7", "first ignoration between the 3rd and 10th plain encounter (mean)", "about the 6th", sfi,
      sfi.mean >= 3 && sfi.mean <= 10, 1);
  add("Fig 7", "plain encounters 13..40 explored <= 15 %", "only sensor errors", sl, sl.mean <= 15, 1);
  add("Fig 7", "cumulative ignored at plain encounter 40 >= 25", "about 30", s40, s40.mean >= 25, 1);
  add("Fig 6", "after 10 encounters of each kind, conductive encounters collected >= 80 %",
      "grasped without exploring", sc, sc.mean >= 80, 1);

  // Figs 8, 9: synchronisation
  const auto& sync = run.table("sync.csv");
  std::vector<double> ratio_early, ratio_late, corr_vh, corr_ha;
  long flat_vh = 0, flat_ha = 0, n_windows = 0;  // second-half windows, over all trials
  for (const auto& [trial, rows] : by_trial(sync)) {
    if (rows.empty()) continue;
    const double last_step = sync.number(rows.back(), "step");
    double early = 0, late_level = 0, cv = 0, ch = 0;
    int ne = 0, nl = 0, nh = 0;
    for (auto i : rows) {
      const double step = sync.number(i, "step");
      const double level = std::max(sync.number(i, "v1h1"), sync.number(i, "v9h9"));
      if (step < 300) early += level, ++ne;
      if (step > 2 * last_step / 3) late_level += level, ++nl;
      if (step > last_step / 2) {
        const double rv = sync.number(i, "corr_v1h1_v9h9"), rh = sync.number(i, "corr_ha2va2_inh");
        cv += rv, ch += rh, ++nh;
        flat_vh += rv == 0, flat_ha += rh == 0, ++n_windows;  // a flat series has no correlation: 0
      }
    }
    if (ne && nl) ratio_early.push_back(early / ne), ratio_late.push_back(late_level / nl);
    if (nh) corr_vh.push_back(cv / nh), corr_ha.push_back(ch / nh);
  }
  const auto se = stat(ratio_early), sla = stat(ratio_late);
  out.push_back({"Fig 8", "late synchronisation level >= 3x the level before step 300", "0.05 -> up to 0.3",
                 fmt::format("{:.3f} -> {:.3f} ({:.1f}x), n={}", se.mean, sla.mean,
                             se.mean > 0 ? sla.mean / se.mean : 0.0, se.n),
                 se.n > 0 && sla.mean >= 3 * se.mean});
  const auto svh = stat(corr_vh), sha = stat(corr_ha);
  // (how many windows had one series flat, i.e. one couple or population silent: they count 0)
  auto flat = [&](long k) {
    return n_windows ? fmt::format("; {:.0f} % of the windows flat, counted 0", 100.0 * k / n_windows) : std::string();
  };
  add("Fig 8", "V1H1-V9H9 correlation over the second half <= -0.5", "about -0.9", svh, svh.mean <= -0.5, 2,
      flat(flat_vh));
  add("Fig 9", "HA2-VA2 inhibitory correlation over the second half >= 0.7", "up to 1.0", sha, sha.mean >= 0.7, 2,
      flat(flat_ha));

  // Figs 10, 11: weights
  const auto& w = run.table("weights.csv");
  std::vector<double> matched, crossed, below_peak;
  std::map<std::string, std::vector<double>> start, end;
  const char* fb[] = {"V1_VA2inh", "V9_VA2exc", "H1_HA2inh", "H9_HA2exc"};
  for (const auto& [trial, rows] : by_trial(w)) {
    auto mean_of = [&](std::size_t i, std::initializer_list<const char*> cols) {
      double s = 0;
      for (const char* c : cols) s += w.number(i, c);
      return s / static_cast<double>(cols.size());
    };
    const auto last = rows.back();
    matched.push_back(mean_of(last, {"V1H1", "V9H9", "H1V1", "H9V9"}));
    const double cross_end = mean_of(last, {"V1H9", "V9H1", "H1V9", "H9V1"});
    crossed.push_back(cross_end);
    double peak = 0;
    for (auto i : rows) peak = std::max(peak, mean_of(i, {"V1H9", "V9H1", "H1V9", "H9V1"}));
    below_peak.push_back(cross_end < peak ? 100.0 : 0.0);
    for (const char* c : fb) start[c].push_back(w.number(rows.front(), c)), end[c].push_back(w.number(last, c));
  }
  const auto sm = stat(matched), sx = stat(crossed), sb = stat(below_peak);
  out.push_back({"Fig 10", "final matched reentrant weights (V1H1, V9H9, H1V1, H9V9) >= 2x the crossed ones",
                 "matched rise faster and higher", fmt::format("{:.4f} vs {:.4f}, n={}", sm.mean, sx.mean, sm.n),
                 sm.n > 0 && sm.mean > 0 && sm.mean >= 2 * sx.mean});  // (all zero, e.g. reentry off: no)
  add("Fig 10", "crossed weights end below their peak (% of trials)", "they decay (epsilon term)", sb,
      sb.n > 0 && sb.mean >= 99.9, 0);
  for (const char* c : fb) {
    const auto s0 = stat(start[c]), s1 = stat(end[c]);
    out.push_back({"Fig 11", fmt::format("{} ends well above its start (>= 2x and +0.01)", c), "grows",
                   fmt::format("{:.4f} -> {:.4f}, n={}", s0.mean, s1.mean, s1.n),
                   s1.n > 0 && s1.mean >= 2 * s0.mean && s1.mean >= s0.mean + 0.01});
  }
}

void s_claims(const RunData& run, std::vector<Claim>& out) {
  const auto& t = run.table("table1.csv");
  auto value = [&](const std::string& measure, const std::string& peg, const std::string& phase, Stat& s) {
    for (std::size_t i = 0; i < t.rows.size(); ++i)
      if (t.rows[i][0] == measure && t.rows[i][1] == peg && t.rows[i][2] == phase) {
        s.mean = t.number(i, "mean"), s.sd = t.number(i, "sd"), s.n = static_cast<int>(run.trial_ids(true).size());  // table1.csv averages ok trials
        return;
      }
  };
  Stat gb[2], ga[2], sb[2], sa[2];
  const char* pegs[] = {"large", "small"};
  for (int k = 0; k < 2; ++k) {
    value("grasped", pegs[k], "before", gb[k]);
    value("grasped", pegs[k], "after", ga[k]);
    value("steps_around", pegs[k], "before", sb[k]);
    value("steps_around", pegs[k], "after", sa[k]);
  }
  const char* paper_gb[] = {"18.2 (1.3)", "18.7 (0.6)"};
  const char* paper_ga[] = {"1.6 (0.8)", "19.2 (0.5)"};
  const char* paper_sb[] = {"41.3 (2.5)", "39.1 (2.0)"};
  const char* paper_sa[] = {"14.6 (1.6)", "12.3 (2.5)"};
  const auto measured = run.experiment.run.measure_encounters;  // [S]: 20 pegs of each kind
  for (int k = 0; k < 2; ++k)
    out.push_back({"Table 1",
                   fmt::format("{} pegs grasped before learning >= 75 % of the {} measured", pegs[k], measured),
                   paper_gb[k], gb[k].text(1), gb[k].n > 0 && gb[k].mean >= 0.75 * static_cast<double>(measured)});
  for (int k = 0; k < 2; ++k)
    out.push_back({"Table 1", fmt::format("steps around {} pegs after <= half of before", pegs[k]),
                   fmt::format("{} -> {}", paper_sb[k], paper_sa[k]),
                   fmt::format("{:.1f} -> {}", sb[k].mean, sa[k].text(1)), sa[k].n > 0 && sa[k].mean <= sb[k].mean / 2});
  out.push_back({"Table 1", "large pegs grasped after <= a quarter of before", fmt::format("{} -> {}", paper_gb[0], paper_ga[0]),
                 fmt::format("{:.1f} -> {}", gb[0].mean, ga[0].text(1)), ga[0].n > 0 && ga[0].mean <= gb[0].mean / 4});
  out.push_back({"Table 1", "small pegs grasped after >= 85 % of before", fmt::format("{} -> {}", paper_gb[1], paper_ga[1]),
                 fmt::format("{:.1f} -> {}", gb[1].mean, ga[1].text(1)),
                 ga[1].n > 0 && ga[1].mean >= 0.85 * gb[1].mean});

  // Fig 5: overlap of the SMM winners of small and large pegs, per trial (each trial's map is its
  // own random map): the Jaccard index of the units that win at least 5 % of a kind's measured
  // encounters, before vs after; mean over trials
  const auto& smm = run.table("smm.csv");
  const int first_unit = smm.column("u0"), c_trial = smm.column("trial"), c_phase = smm.column("phase"),
            c_kind = smm.column("kind");
  auto overlap = [&](long trial, const std::string& phase) {
    std::map<std::string, std::map<int, int>> wins;
    std::map<std::string, int> total;
    for (const auto& row : smm.rows) {
      if (std::stol(row[c_trial]) != trial || row[c_phase] != phase) continue;
      const int best = smm_peak(row, first_unit).unit;
      if (best < 0) continue;  // no winner
      ++wins[row[c_kind]][best];
      ++total[row[c_kind]];
    }
    auto set_of = [&](const std::string& k) {
      std::vector<int> s;
      for (const auto& [u, n] : wins[k])
        if (n >= 0.05 * total[k]) s.push_back(u);
      return s;
    };
    const auto a = set_of("small"), b = set_of("large");
    std::vector<int> both, either;
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
    std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(either));
    // no winner at all: the trial has no overlap to measure (NaN, left out of the mean)
    return either.empty() ? std::nan("") : static_cast<double>(both.size()) / static_cast<double>(either.size());
  };
  std::vector<double> before, after;
  for (const auto trial : run.trial_ids(true)) {
    const double b = overlap(trial, "before"), a = overlap(trial, "after");
    if (!std::isnan(b)) before.push_back(b);
    if (!std::isnan(a)) after.push_back(a);
  }
  const auto sb5 = stat(before), sa5 = stat(after);
  out.push_back({"Fig 5", "SMM winners of small and large pegs overlap before (Jaccard >= 0.3) and little after (<= 0.15)",
                 "indistinguishable -> four distinct clusters",
                 fmt::format("{:.2f} -> {:.2f}, n={}", sb5.mean, sa5.mean, sa5.n),
                 sa5.n > 0 && sb5.mean >= 0.3 && sa5.mean <= 0.15});
}

}  // namespace

std::vector<Claim> claims(const RunData& run) {
  std::vector<Claim> out;
  if (run.experiment.run.model == "reentrant")
    h_claims(run, out);
  else
    s_claims(run, out);
  return out;
}

}  // namespace categorize::report
