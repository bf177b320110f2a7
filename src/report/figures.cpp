// src/report/figures.cpp
#include "report/figures.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "experiment/trial.h"
#include "output/files.h"

namespace categorize::report {

namespace fs = std::filesystem;

namespace {

bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

std::string terminal(const std::string& format, int w, int h) {
  return format == "svg" ? fmt::format("set terminal svg size {},{} font 'Sans,12' background '#ffffff'", w, h)
                         : fmt::format("set terminal pngcairo size {},{} font 'Sans,11'", w, h);
}

// Runs one gnuplot script in `dir` (so data paths are relative to it); throws on failure.
void gnuplot(const fs::path& dir, const std::string& name, const std::string& script) {
  output::write_atomic(dir / (name + ".gp"), script);
  const std::string cmd = fmt::format("cd '{}' && gnuplot '{}.gp' 2> '{}.log'", dir.string(), name, name);
  if (std::system(cmd.c_str()) != 0)
    throw std::runtime_error(fmt::format("gnuplot failed on {}: see {}", (dir / (name + ".gp")).string(),
                                         (dir / (name + ".log")).string()));
  fs::remove(dir / (name + ".log"));
}

const char* kCommon =
    "set datafile separator ','\n"
    "set grid lc rgb '#dddddd'\n"
    "set autoscale xfix\n"
    "set key top left box opaque\n";

// ext: "png" or "svg"
std::vector<Figure> h_figures(const RunData& run, const fs::path& dir, const std::string& ext, long trial) {
  std::vector<Figure> figs;
  const std::string plain = run.experiment.run.stop_kind;
  gnuplot(dir, "fig7",
          fmt::format("{}\nset output 'fig7.{}'\n{}"
                      "set title 'Fig 7: cumulative explored and ignored {} objects (mean +- sd over {} trials)'\n"
                      "set xlabel '{} objects encountered'\nset ylabel 'cumulative number of objects'\nset yrange [0:*]\n"
                      "plot '../cumulative.csv' skip 1 using 1:($2-$3):($2+$3) with filledcurves fc rgb '#a8c0ff' "
                      "fs transparent solid 0.5 notitle, \\\n"
                      "  '' skip 1 using 1:($4-$5):($4+$5) with filledcurves fc rgb '#ffb0a0' fs transparent solid 0.5 "
                      "notitle, \\\n"
                      "  '' skip 1 using 1:2 with linespoints pt 7 ps 0.6 lw 2 lc rgb '#2040c0' title 'explored', \\\n"
                      "  '' skip 1 using 1:4 with linespoints pt 5 ps 0.6 lw 2 lc rgb '#c03020' title 'ignored'\n",
                      terminal(ext, 800, 500), ext, kCommon, plain, run.trial_ids().size(), plain));
  figs.push_back({"fig7." + ext, "Fig 7: cumulative number of explored and ignored non-conductive objects"});
  const std::string sel = fmt::format("($1=={}?", trial);
  gnuplot(dir, "fig8",
          fmt::format("{}\nset output 'fig8.{}'\n{}set multiplot layout 2,1 title 'Fig 8: synchronisation in the "
                      "classification couple (trial {})'\n"
                      "set ylabel 'synchronisation'\nset xlabel 'step (0.1 s)'\n"
                      "plot '../sync.csv' skip 1 using 2:{}$3:1/0) with lines lw 1.5 lc rgb '#2040c0' title 'V1H1', "
                      "'' skip 1 using 2:{}$4:1/0) with lines lw 1.5 lc rgb '#c03020' title 'V9H9'\n"
                      "set ylabel 'correlation'\nset yrange [-1.05:1.05]\n"
                      "plot '../sync.csv' skip 1 using 2:{}$5:1/0) with lines lw 1.5 lc rgb '#404040' title "
                      "'corr(V1H1, V9H9), sliding window'\nunset multiplot\n",
                      terminal(ext, 800, 700), ext, kCommon, trial, sel, sel, sel));
  figs.push_back({"fig8." + ext, "Fig 8: synchronisation V1H1, V9H9 and their sliding correlation"});
  gnuplot(dir, "fig9",
          fmt::format("{}\nset output 'fig9.{}'\n{}set multiplot layout 2,1 title 'Fig 9: HA2 and VA2 inhibitory "
                      "populations (trial {})'\n"
                      "set ylabel 'synchronisation'\nset xlabel 'step (0.1 s)'\n"
                      "plot '../sync.csv' skip 1 using 2:{}$6:1/0) with lines lw 1.5 lc rgb '#2040c0' title "
                      "'HA2 inh x VA2 inh'\n"
                      "set ylabel 'correlation'\nset yrange [-1.05:1.05]\n"
                      "plot '../sync.csv' skip 1 using 2:{}$7:1/0) with lines lw 1.5 lc rgb '#404040' title "
                      "'corr(HA2 inh, VA2 inh), sliding window'\nunset multiplot\n",
                      terminal(ext, 800, 700), ext, kCommon, trial, sel, sel));
  figs.push_back({"fig9." + ext, "Fig 9: synchronisation of the inhibitory populations of HA2 and VA2"});
  auto lines = [&](std::initializer_list<std::pair<int, const char*>> cols) {
    std::string s = "plot ";
    bool first = true;
    for (const auto& [c, name] : cols) {
      s += fmt::format("{}'../weights.csv' skip 1 using 3:{}${}:1/0) with linespoints pt 7 ps 0.5 lw 1.5 title '{}'",
                       first ? "" : ", ", sel, c, name);
      first = false;
    }
    return s + "\n";
  };
  gnuplot(dir, "fig10",
          fmt::format("{}\nset output 'fig10.{}'\n{}set multiplot layout 2,1 title 'Fig 10: reentrant weights "
                      "(trial {})'\nset xlabel 'objects explored'\nset ylabel 'mean weight onto V'\n{}"
                      "set ylabel 'mean weight onto H'\n{}unset multiplot\n",
                      terminal(ext, 800, 700), ext, kCommon, trial,
                      lines({{4, "V1H1"}, {5, "V9H9"}, {6, "V1H9"}, {7, "V9H1"}}),
                      lines({{8, "H1V1"}, {9, "H9V9"}, {10, "H1V9"}, {11, "H9V1"}})));
  figs.push_back({"fig10." + ext, "Fig 10: weights between the visual and haptic feature maps"});
  gnuplot(dir, "fig11",
          fmt::format("{}\nset output 'fig11.{}'\n{}set multiplot layout 2,1 title 'Fig 11: feature map -> "
                      "attention map weights (trial {})'\nset xlabel 'objects explored'\nset ylabel 'mean weight'\n{}{}"
                      "unset multiplot\n",
                      terminal(ext, 800, 700), ext, kCommon, trial,
                      lines({{14, "H1 -> HA2 inh"}, {15, "H9 -> HA2 exc"}}),
                      lines({{12, "V1 -> VA2 inh"}, {13, "V9 -> VA2 exc"}})));
  figs.push_back({"fig11." + ext, "Fig 11: weights from the feature maps onto the attention populations"});
  return figs;
}

// Figs 5 and 6 are drawn once onto a Canvas: OpenCV pixels written as PNG, or the same shapes as SVG.
class Canvas {
 public:
  Canvas(int width, int height, const std::string& format) : svg_(format == "svg") {
    if (!svg_)
      png_ = cv::Mat(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
    else
      out_ = fmt::format(
          "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
          "width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\">\n"
          "<rect width=\"{0}\" height=\"{1}\" fill=\"#ffffff\"/>\n",
          width, height);
  }
  // thickness cv::FILLED fills
  void rect(cv::Point a, cv::Point b, const cv::Scalar& c, int thickness) {
    if (!svg_) return cv::rectangle(png_, a, b, c, thickness);
    out_ += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" {}/>\n", std::min(a.x, b.x),
                        std::min(a.y, b.y), std::abs(b.x - a.x), std::abs(b.y - a.y), paint(c, thickness));
  }
  void circle(cv::Point at, int r, const cv::Scalar& c, int thickness, int line = cv::LINE_8) {
    if (!svg_) return cv::circle(png_, at, r, c, thickness, line);
    out_ += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" {}/>\n", at.x, at.y, r, paint(c, thickness));
  }
  void polyline(const std::vector<cv::Point>& points, const cv::Scalar& c) {
    if (!svg_) return cv::polylines(png_, points, false, c, 1, cv::LINE_AA);
    out_ += "<polyline points=\"";
    for (const auto& p : points) out_ += fmt::format("{},{} ", p.x, p.y);
    out_ += fmt::format("\" {}/>\n", paint(c, 1));
  }
  // `at` is the left end of the baseline, as in cv::putText
  void text(const std::string& s, cv::Point at, double scale, const cv::Scalar& c) {
    if (!svg_) return cv::putText(png_, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, c, 1, cv::LINE_AA);
    std::string escaped;
    for (char ch : s) escaped += ch == '&' ? "&amp;" : ch == '<' ? "&lt;" : ch == '>' ? "&gt;" : std::string(1, ch);
    out_ +=
        fmt::format("<text x=\"{}\" y=\"{}\" font-family=\"sans-serif\" font-size=\"{:.1f}\" fill=\"{}\">{}</text>\n",
                    at.x, at.y, 30 * scale, hex(c), escaped);
  }
  // a BGR image with each pixel drawn as a cell x cell square, top left at `at`
  void image(const cv::Mat& bgr, cv::Point at, int cell) {
    if (!svg_) {
      cv::Mat big;
      cv::resize(bgr, big, cv::Size(bgr.cols * cell, bgr.rows * cell), 0, 0, cv::INTER_NEAREST);
      return big.copyTo(png_(cv::Rect(at.x, at.y, big.cols, big.rows)));
    }
    for (int r = 0; r < bgr.rows; ++r)
      for (int col = 0; col < bgr.cols; ++col) {
        const auto& v = bgr.at<cv::Vec3b>(r, col);
        out_ += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>\n", at.x + col * cell,
                            at.y + r * cell, cell, cell, hex(cv::Scalar(v[0], v[1], v[2])));
      }
  }
  void save(const fs::path& file) const {
    if (svg_) return output::write_atomic(file, out_ + "</svg>\n");
    if (!cv::imwrite(file.string(), png_)) throw std::runtime_error("cannot write " + file.string());
  }

 private:
  static std::string hex(const cv::Scalar& c) {
    return fmt::format("#{:02x}{:02x}{:02x}", static_cast<int>(c[2]), static_cast<int>(c[1]), static_cast<int>(c[0]));
  }
  static std::string paint(const cv::Scalar& c, int thickness) {
    return thickness == cv::FILLED ? fmt::format("fill=\"{}\"", hex(c))
                                   : fmt::format("fill=\"none\" stroke=\"{}\" stroke-width=\"{}\"", hex(c), thickness);
  }
  bool svg_;
  cv::Mat png_;
  std::string out_;
};

// Fig 6: top views of trial `trial` early and late, drawn on the arena.
Figure fig6(const RunData& run, const fs::path& dir, const std::string& format, long trial) {
  const auto& e = run.experiment;
  const int side = 420, margin = 20;
  const double scale = (side - 2 * margin) / e.world.arena_size;
  auto px = [&](int panel, double x, double y) {  // panel 0 left, 1 right, below the titles
    return cv::Point(panel * side + margin + static_cast<int>(x * scale),
                     30 + side - margin - static_cast<int>(y * scale));
  };
  // windows: the first 6 encounters, and 6 encounters after the robot met 10 of each kind
  const auto& enc = run.table("encounters.csv");
  std::vector<long> ends;
  std::map<std::string, int> seen;
  long ten_each = -1;
  for (std::size_t i = 0; i < enc.rows.size(); ++i) {
    if (enc.number(i, "trial") != trial) continue;
    ends.push_back(static_cast<long>(enc.number(i, "step")));
    ++seen[enc.rows[i][enc.column("kind")]];
    bool all = seen.size() >= e.objects.size();
    for (const auto& [k, n] : seen) all = all && n >= experiment::kFig6EachKind;
    if (all && ten_each < 0) ten_each = static_cast<long>(ends.size());
  }
  const long last_step = ends.empty() ? 0 : ends.back();
  const long before_end = ends.size() > 6 ? ends[5] : last_step / 2;
  const long after_start = ten_each >= 0 && ten_each < static_cast<long>(ends.size()) ? ends[ten_each - 1] : last_step / 2;
  const long after_end = ten_each >= 0 && ten_each + 6 < static_cast<long>(ends.size()) ? ends[ten_each + 5] : last_step;
  Canvas canvas(2 * side, side + 30, format);
  const auto& objs = run.table("objects.csv");
  const auto& traj = run.table("trajectory.csv");
  for (int panel = 0; panel < 2; ++panel) {
    canvas.rect(px(panel, 0, e.world.arena_size), px(panel, e.world.arena_size, 0), cv::Scalar(60, 60, 60), 3);
    const long from = panel == 0 ? 0 : after_start, to = panel == 0 ? before_end : after_end;
    // the layout written last at or before the window's start (folders before 15 Dec: the start only)
    const bool stepped = std::find(objs.header.begin(), objs.header.end(), "step") != objs.header.end();
    double at = 0;
    for (std::size_t i = 0; stepped && i < objs.rows.size(); ++i)
      if (objs.number(i, "trial") == trial && objs.number(i, "step") <= from) at = std::max(at, objs.number(i, "step"));
    for (std::size_t i = 0; i < objs.rows.size(); ++i) {
      if (objs.number(i, "trial") != trial || (stepped && objs.number(i, "step") != at)) continue;
      const std::string kind = objs.rows[i][objs.column("kind")];
      double d = 0.015;
      bool striped = false;
      for (const auto& k : e.objects)
        if (k.name == kind) d = k.diameter, striped = k.surface == "striped";
      const auto c = px(panel, objs.number(i, "x"), objs.number(i, "y"));
      const int r = std::max(3, static_cast<int>(0.5 * d * scale));
      canvas.circle(c, r, striped ? cv::Scalar(120, 120, 120) : cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA);
      canvas.circle(c, r, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
    std::vector<cv::Point> path;
    for (std::size_t i = 0; i < traj.rows.size(); ++i) {
      if (traj.number(i, "trial") != trial) continue;
      const double step = traj.number(i, "step");
      if (step < from || step > to) continue;
      path.push_back(px(panel, traj.number(i, "x"), traj.number(i, "y")));
      if (traj.number(i, "gripper") > 200) canvas.circle(path.back(), 3, cv::Scalar(30, 30, 220), cv::FILLED);
    }
    if (path.size() > 1) canvas.polyline(path, cv::Scalar(200, 90, 20));
    if (!path.empty()) canvas.circle(path.front(), 5, cv::Scalar(40, 160, 40), 2);
    const std::string title = panel == 0 ? fmt::format("before learning: steps 0-{}", to)
                                         : fmt::format("after {} of each kind: steps {}-{}", experiment::kFig6EachKind, from, to);
    canvas.text(title, cv::Point(panel * side + 12, 20), 0.5, cv::Scalar(0, 0, 0));
  }
  // the legend names the run's own object kinds (grey = striped surface), with their diameters
  std::vector<std::string> grey, white, legend;
  for (const auto& k : e.objects)
    (k.surface == "striped" ? grey : white).push_back(fmt::format("{} ({:g} cm)", k.name, 100 * k.diameter));
  if (!grey.empty()) legend.push_back(fmt::format("grey: {}", fmt::join(grey, ", ")));
  if (!white.empty()) legend.push_back(fmt::format("white: {}", fmt::join(white, ", ")));
  legend.push_back("blue path, red: gripper closed, green: start");
  canvas.text(fmt::format("{}", fmt::join(legend, "; ")), cv::Point(12, side + 24),
              0.42, cv::Scalar(60, 60, 60));
  canvas.save(dir / ("fig6." + format));
  return {"fig6." + format, fmt::format("Fig 6: trajectory of trial {} before and after learning", trial)};
}

// [S] Fig 5: mean SMM activation per group (phase x peg x circling direction) as maps, for one
// trial (each trial's map starts from its own random weights, so units of different trials do not
// correspond), each panel scaled to its own maximum. Each encounter counts relative to its own
// peak: before learning the random weights are far from every input and the peaks are 1e-45..1e-6
// (median ~1e-29; some underflow to 0 and have no winner), after learning ~1, so raw means would
// show only the after maps.
Figure fig5(const RunData& run, const fs::path& dir, const std::string& format, long trial) {
  const auto& smm = run.table("smm.csv");
  const int c_trial = smm.column("trial"), c_phase = smm.column("phase"), c_kind = smm.column("kind"),
            c_dir = smm.column("direction"), first = smm.column("u0");
  const int units = static_cast<int>(smm.header.size()) - first;
  int side = 1;
  while (side * side < units) ++side;
  const char* phases[] = {"before", "after"};
  const char* kinds[] = {"small", "large"};
  const char* dirs[] = {"1", "-1"};
  const int cell = 14, pad = 24, map_px = side * cell;
  Canvas canvas(2 * 2 * (map_px + pad) + 40, 2 * (map_px + pad) + 40, format);
  for (int ph = 0; ph < 2; ++ph)
    for (int k = 0; k < 2; ++k)
      for (int d = 0; d < 2; ++d) {
        std::vector<double> mean(units, 0.0);
        int n = 0;
        for (const auto& row : smm.rows) {
          if (std::stol(row[c_trial]) != trial || row[c_phase] != phases[ph] || row[c_kind] != kinds[k] ||
              row[c_dir] != dirs[d])
            continue;
          const double peak = smm_peak(row, first).activation;
          if (peak <= 0) continue;  // no winner: left out, as the Fig 5 claim does
          for (int u = 0; u < units; ++u) mean[u] += std::stod(row[first + u]) / peak;
          ++n;
        }
        double hi = 1e-12;
        for (auto& m : mean) m = n ? m / n : 0, hi = std::max(hi, m);
        cv::Mat gray(side, side, CV_8UC1, cv::Scalar(0));
        for (int u = 0; u < units; ++u) gray.at<std::uint8_t>(u / side, u % side) = static_cast<std::uint8_t>(255 * mean[u] / hi);
        cv::Mat colour;
        cv::applyColorMap(gray, colour, cv::COLORMAP_VIRIDIS);
        const int x = 20 + (ph * 2 + d) * (map_px + pad) + (ph ? 20 : 0), y = 40 + k * (map_px + pad);
        canvas.image(colour, cv::Point(x, y), cell);
        canvas.text(fmt::format("{} {} (n={})", kinds[k], d == 0 ? "left" : "right", n), cv::Point(x, y - 5),
                    0.38, cv::Scalar(0, 0, 0));
      }
  canvas.text("before learning", cv::Point(20, 18), 0.55, cv::Scalar(0, 0, 0));
  canvas.text("after learning", cv::Point(40 + 2 * (map_px + pad), 18), 0.55, cv::Scalar(0, 0, 0));
  canvas.save(dir / ("fig5." + format));
  return {"fig5." + format,
          fmt::format("Fig 5: mean SMM activation of trial {} (each encounter relative to its peak, each panel to its "
                      "maximum) for small / large pegs, circled left / right, before and after", trial)};
}

}  // namespace

std::vector<Figure> write_figures(const RunData& run, const fs::path& dir, const std::string& format, std::string& note) {
  std::vector<Figure> figs;
  // the first trial that finished (a failed one may lack its later phases)
  const auto ok = run.trial_ids(true), ids = ok.empty() ? run.trial_ids() : ok;
  const long trial = ids.empty() ? 0 : static_cast<long>(ids.front());
  const std::string ext = format == "svg" ? "svg" : "png";
  // an earlier report's figures (either format) would be left beside these, unlinked
  for (const char* name : {"fig5", "fig6", "fig7", "fig8", "fig9", "fig10", "fig11"})
    for (const char* e : {".png", ".svg"}) fs::remove(dir / (name + std::string(e)));
  figs.push_back(fig6(run, dir, ext, trial));
  if (run.experiment.run.model == "smm") {
    figs.push_back(fig5(run, dir, ext, trial));
    return figs;
  }
  if (!have_gnuplot()) {
    note = "gnuplot was not found, so Figs 7-11 were not drawn (scripts/install-deps.sh installs gnuplot-nox).";
    return figs;
  }
  for (auto& f : h_figures(run, dir, ext, trial)) figs.push_back(f);
  return figs;
}

}  // namespace categorize::report
