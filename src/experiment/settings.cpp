// src/experiment/settings.cpp: TOML files (toml++) -> flat located settings.
#include "experiment/settings.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

namespace categorize::experiment {

namespace fs = std::filesystem;

std::string Problem::format() const {
  std::string place = where.file;
  if (where.line > 0) place += fmt::format(":{}:{}", where.line, where.column);
  return key.empty() ? fmt::format("{}: {}", place, message) : fmt::format("{}: {}: {}", place, key, message);
}

static std::string join(const std::vector<Problem>& problems) {
  std::string s;
  for (const auto& p : problems) s += p.format() + "\n";
  return s;
}

BadInput::BadInput(std::vector<Problem> problems) : std::runtime_error(join(problems)), problems_(std::move(problems)) {}

BadInput bad_input(const std::string& where, const std::string& message) {
  Problem p;
  p.where.file = where;
  p.message = message;
  return BadInput({p});
}

namespace {

Location at(const std::string& file, const toml::source_region& r) {
  return {file, static_cast<int>(r.begin.line), static_cast<int>(r.begin.column)};
}

Setting to_setting(const toml::node& node, Location where) {
  Setting s;
  s.where = std::move(where);
  if (auto v = node.as_boolean()) {
    s.value = v->get(), s.toml_type = "boolean";
  } else if (auto i = node.as_integer()) {
    s.value = std::int64_t{i->get()}, s.toml_type = "integer";
  } else if (auto d = node.as_floating_point()) {
    s.value = d->get(), s.toml_type = "float";
  } else if (auto t = node.as_string()) {
    s.value = t->get(), s.toml_type = "string";
  } else {
    s.toml_type = node.is_array() ? "array" : "date/time";
  }
  return s;
}

void flatten(const toml::table& table, const std::string& prefix, const std::string& file, Settings& out) {
  for (auto&& [k, node] : table) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (prefix.empty() && key == "include") continue;
    if (const auto* sub = node.as_table()) {
      flatten(*sub, key, file, out);
    } else {
      out[key] = to_setting(node, at(file, k.source()));
    }
  }
}

struct Reader {
  std::vector<Problem>& problems;
  std::vector<fs::path> stack;  // canonical paths being read, for cycle detection

  // `written`: the include entry as the including file spells it (relative to that file's folder)
  void read(const fs::path& file, const std::string& shown, const Location& included_at, Settings& out,
            const std::string& written = "") {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(file, ec);
    if (std::find(stack.begin(), stack.end(), canonical) != stack.end()) {
      problems.push_back({included_at, "include", fmt::format("circular include of \"{}\"", shown)});
      return;
    }
    std::ifstream in(file, std::ios::binary);
    if (!in || fs::is_directory(file, ec)) {
      const std::string why = fs::is_directory(file, ec) ? "is a directory" : std::strerror(errno);
      if (included_at.file.empty())
        problems.push_back(bad_input(shown, fmt::format("cannot read the file ({})", why)).problems().front());
      else
        problems.push_back({included_at, "include",
                            written.empty() || written == shown
                                ? fmt::format("cannot read \"{}\" ({})", shown, why)
                                : fmt::format("cannot read \"{}\" (\"{}\" from this file's folder; {})", shown,
                                              written, why)});
      return;
    }
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    toml::table table;
    try {
      table = toml::parse(text, shown);
    } catch (const toml::parse_error& e) {
      problems.push_back({at(shown, e.source()), "syntax", std::string(e.description())});
      return;
    }
    stack.push_back(canonical);
    if (const auto* inc = table.get("include")) {
      const Location where = at(shown, inc->source());
      std::vector<const toml::node*> items;
      if (const auto* arr = inc->as_array())
        for (const auto& n : *arr) items.push_back(&n);
      else
        items.push_back(inc);
      for (const auto* n : items) {
        const auto name = n->value<std::string>();
        if (!name) {
          problems.push_back({where, "include", "must be a file name or a list of file names"});
          continue;
        }
        const fs::path target = file.parent_path() / *name;
        fs::path shown_target = fs::path(shown).parent_path() / *name;
        read(target, shown_target.lexically_normal().string(), at(shown, n->source()), out, *name);
      }
    }
    flatten(table, "", shown, out);
    stack.pop_back();
  }
};

}  // namespace

Settings read_settings(const fs::path& file, std::vector<Problem>& problems) {
  Settings out;
  Reader{problems, {}}.read(file, file.string(), Location{}, out);
  return out;
}

void apply_override(Settings& settings, const std::string& assignment, int index, std::vector<Problem>& problems) {
  const Location where{fmt::format("--set #{}", index), 0, 0};
  const auto eq = assignment.find('=');
  const std::string key = assignment.substr(0, eq);
  if (eq == std::string::npos || key.empty()) {
    problems.push_back({where, assignment, "expected KEY=VALUE, e.g. --set model.beta=0.6"});
    return;
  }
  const std::string text = assignment.substr(eq + 1);
  Setting s;
  try {
    const toml::table t = toml::parse("v = " + text);
    s = to_setting(*t.get("v"), where);
  } catch (const toml::parse_error&) {
    s.value = text, s.toml_type = "string";  // a bare word such as plain or smm
    s.where = where;
  }
  settings[key] = std::move(s);
}

static std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string closest_key(const std::string& key, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, key.size() / 4) + 1;
  for (const auto& k : known) {
    const std::size_t d = edit_distance(key, k);
    if (d < best_d) best_d = d, best = k;
  }
  return best;
}

}  // namespace categorize::experiment
