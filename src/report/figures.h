// src/report/figures.h: the papers' figures from a run folder: gnuplot for curves (Figs 7-11),
// OpenCV (PNG) or plain SVG for the arena top views (Fig 6) and the SMM activation maps ([S] Fig 5).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "report/run_data.h"

namespace categorize::report {

struct Figure {
  std::string file;     // e.g. "fig7.png", inside the report folder
  std::string caption;
};

// Writes the figures into `dir`, all in `format` ("png" or "svg"), after removing the figure files
// of an earlier report there (fig5-fig11, either format). If gnuplot is missing, the gnuplot
// figures are skipped and `note` says so.
std::vector<Figure> write_figures(const RunData& run, const std::filesystem::path& dir, const std::string& format,
                                  std::string& note);

}  // namespace categorize::report
