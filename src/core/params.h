// src/core/params.h: parameter tables. Each module declares its parameters once, in a
// ParamTable bound to the fields of its plain parameter struct: key, default, unit, allowed
// range and the reason for the default. The experiment loader validates against these tables,
// `categorize validate` prints them, and docs/PARAMETERS.md is generated from them.
#pragma once
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace categorize {

using Value = std::variant<bool, std::int64_t, double, std::string>;
enum class Kind { boolean, integer, real, text };

std::string kind_name(Kind k);
// TOML spelling of a value: true, 12, 0.5 (shortest exact form), "text".
std::string format_value(const Value& v);

// A numeric interval; an open end excludes the bound.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Bounds closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Bounds open(double lo, double hi) { return {lo, hi, true, true}; }
  static Bounds at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, true}; }
  static Bounds above(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, true}; }
  bool contains(double x) const;
  std::string describe() const;  // "(0, 1)", "[0, 255]", ">= 1", "> 0"
};

struct ParamSpec {
  std::string key;                   // full key, e.g. "model.beta"; for object kinds, the field ("count")
  Kind kind = Kind::real;
  Value default_value;
  Bounds bounds;                     // numeric kinds
  std::vector<std::string> choices;  // text kind; empty = any text
  std::string unit;                  // "s", "m", "kg", "1" (dimensionless), "raw 0..255", ...
  std::string doc;                   // what it is and why this default
  // Allowed values in words, for error messages: "(0, 1)", "one of: striped, plain".
  std::string allowed() const;
  // Checks kind and range of v (an integer is accepted for a real); returns the problem or "".
  std::string check(const Value& v) const;
};

template <class P>
class ParamTable {
 public:
  template <class M>
  ParamTable& real(std::string key, M P::*m, double def, Bounds b, std::string unit, std::string doc) {
    return add({std::move(key), Kind::real, def, b, {}, std::move(unit), std::move(doc)},
               [m](P& p, const Value& v) { p.*m = static_cast<M>(as_real(v)); },
               [m](const P& p) -> Value { return static_cast<double>(p.*m); });
  }
  template <class M>
  ParamTable& integer(std::string key, M P::*m, std::int64_t def, Bounds b, std::string unit, std::string doc) {
    return add({std::move(key), Kind::integer, def, b, {}, std::move(unit), std::move(doc)},
               [m](P& p, const Value& v) { p.*m = static_cast<M>(std::get<std::int64_t>(v)); },
               [m](const P& p) -> Value { return static_cast<std::int64_t>(p.*m); });
  }
  ParamTable& boolean(std::string key, bool P::*m, bool def, std::string doc) {
    return add({std::move(key), Kind::boolean, def, {}, {}, "-", std::move(doc)},
               [m](P& p, const Value& v) { p.*m = std::get<bool>(v); },
               [m](const P& p) -> Value { return p.*m; });
  }
  ParamTable& text(std::string key, std::string P::*m, std::string def, std::vector<std::string> choices,
                   std::string doc) {
    return add({std::move(key), Kind::text, def, {}, std::move(choices), "-", std::move(doc)},
               [m](P& p, const Value& v) { p.*m = std::get<std::string>(v); },
               [m](const P& p) -> Value { return p.*m; });
  }

  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& key) const {
    for (const auto& s : specs_)
      if (s.key == key) return &s;
    return nullptr;
  }
  P defaults() const {
    P p{};
    for (std::size_t i = 0; i < specs_.size(); ++i) setters_[i](p, specs_[i].default_value);
    return p;
  }
  // Sets a field after checking it; returns the problem or "" (then p is changed).
  std::string set(P& p, const std::string& key, const Value& v) const {
    for (std::size_t i = 0; i < specs_.size(); ++i) {
      if (specs_[i].key != key) continue;
      if (auto problem = specs_[i].check(v); !problem.empty()) return problem;
      setters_[i](p, v);
      return "";
    }
    return "unknown key";
  }
  Value get(const P& p, const std::string& key) const {
    for (std::size_t i = 0; i < specs_.size(); ++i)
      if (specs_[i].key == key) return getters_[i](p);
    return std::string{};
  }

 private:
  static double as_real(const Value& v) {
    if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
    return std::get<double>(v);
  }
  ParamTable& add(ParamSpec s, std::function<void(P&, const Value&)> set,
                  std::function<Value(const P&)> get) {
    specs_.push_back(std::move(s));
    setters_.push_back(std::move(set));
    getters_.push_back(std::move(get));
    return *this;
  }
  std::vector<ParamSpec> specs_;
  std::vector<std::function<void(P&, const Value&)>> setters_;
  std::vector<std::function<Value(const P&)>> getters_;
};

}  // namespace categorize
