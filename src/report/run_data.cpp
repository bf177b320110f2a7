// src/report/run_data.cpp
#include "report/run_data.h"

#include <fmt/format.h>

#include <regex>

#include "output/files.h"

namespace categorize::report {

namespace fs = std::filesystem;
using experiment::BadInput;

int Table::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  throw std::runtime_error(fmt::format("no column {}", name));
}

double Table::number(std::size_t row, const std::string& name) const { return std::stod(rows[row][column(name)]); }

SmmPeak smm_peak(const std::vector<std::string>& row, int first_unit) {
  SmmPeak p;
  for (std::size_t u = first_unit; u < row.size(); ++u)
    if (const double a = std::stod(row[u]); a > p.activation) p = {static_cast<int>(u) - first_unit, a};
  return p;
}

const Table& RunData::table(const std::string& file) const { return tables.at(file); }

std::vector<std::int64_t> RunData::trial_ids(bool ok_only) const {
  std::vector<std::int64_t> ids;
  const auto& t = table("trials.csv");
  const int status = t.column("status");
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (!ok_only || t.rows[i][status] == "ok") ids.push_back(static_cast<std::int64_t>(t.number(i, "trial")));
  return ids;
}

RunData read_run(const fs::path& dir) {
  auto missing = [&](const std::string& name) {
    return experiment::bad_input((dir / name).string(), fmt::format("missing: {} is not a finished run folder (run `categorize run` to completion first)",
                                  dir.string()));
  };
  RunData d;
  d.dir = dir;
  if (!fs::exists(dir / "config.toml")) throw missing("config.toml");
  d.experiment = experiment::load_experiment(dir / "config.toml");
  if (!fs::exists(dir / "manifest.json")) throw missing("manifest.json");
  const std::string manifest = output::read_file(dir / "manifest.json");
  std::smatch m;
  if (std::regex_search(manifest, m, std::regex("\"config_hash\": \"([0-9a-f]+)\""))) d.config_hash = m[1];
  if (std::regex_search(manifest, m, std::regex("\"revision\": \"([^\"]*)\""))) d.version = m[1];
  std::vector<std::string> files = {"trials.csv", "encounters.csv", "objects.csv", "trajectory.csv"};
  if (d.experiment.run.model == "reentrant")
    for (const char* f : {"cumulative.csv", "sync.csv", "weights.csv"}) files.push_back(f);
  else
    for (const char* f : {"table1.csv", "smm.csv"}) files.push_back(f);
  for (const auto& f : files) {
    if (!fs::exists(dir / f)) throw missing(f);
    auto rows = output::parse_csv(output::read_file(dir / f));
    Table t;
    if (!rows.empty()) {
      t.header = rows.front();
      rows.erase(rows.begin());
    }
    t.rows = std::move(rows);
    d.tables[f] = std::move(t);
  }
  return d;
}

}  // namespace categorize::report
