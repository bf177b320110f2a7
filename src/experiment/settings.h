// src/experiment/settings.h: reading experiment files into flat, located settings.
// A file may `include = ["../configs/x.toml", ...]` (paths relative to the including file);
// included files are read first, in order, and later keys override earlier ones; `--set
// KEY=VALUE` overrides last. Problems are collected, never thrown one by one, so a user sees
// every mistake of a file at once.
#pragma once
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/params.h"

namespace categorize::experiment {

struct Location {
  std::string file;  // as the user named it; "--set" for command-line overrides
  int line = 0;      // 1-based; 0 = the file as a whole
  int column = 0;
};

struct Problem {
  Location where;
  std::string key;      // the dotted key, or a word such as "syntax", "include"
  std::string message;  // what is wrong (allowed: ...)
  std::string format() const;  // FILE:LINE:COL: KEY: message
};

// Thrown when input is bad; main prints every problem and exits with code 2.
class BadInput : public std::runtime_error {
 public:
  explicit BadInput(std::vector<Problem> problems);
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::vector<Problem> problems_;
};

// Bad input about a file, folder or option as a whole: "WHERE: message".
BadInput bad_input(const std::string& where, const std::string& message);

struct Setting {
  std::optional<Value> value;  // empty: a TOML type no key accepts (array, date, ...)
  std::string toml_type;       // "integer", "float", "array", ... for messages
  Location where;
};
using Settings = std::map<std::string, Setting>;  // full dotted key -> last value given

// Reads `file` and its includes; appends problems (syntax, unreadable, missing or circular include).
Settings read_settings(const std::filesystem::path& file, std::vector<Problem>& problems);
// Applies `--set KEY=VALUE` (VALUE in TOML syntax; bare words are taken as strings).
void apply_override(Settings& settings, const std::string& assignment, int index, std::vector<Problem>& problems);

// The closest known key to a misspelt one, or "" if none is close.
std::string closest_key(const std::string& key, const std::vector<std::string>& known);

}  // namespace categorize::experiment
