// src/core/params.cpp: checks and spellings for parameter values.
#include "core/params.h"

#include <fmt/format.h>

#include <charconv>

namespace categorize {

std::string kind_name(Kind k) {
  switch (k) {
    case Kind::boolean: return "a boolean";
    case Kind::integer: return "an integer";
    case Kind::real: return "a number";
    case Kind::text: return "a string";
  }
  return "?";
}

static std::string shortest(double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep it a TOML float
  return s;
}

std::string format_value(const Value& v) {
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&v)) return shortest(*d);
  std::string out = "\"";
  for (char c : std::get<std::string>(v)) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

bool Bounds::contains(double x) const {
  if (std::isnan(x)) return false;
  if (lo_open ? !(x > lo) : !(x >= lo)) return false;
  if (hi_open ? !(x < hi) : !(x <= hi)) return false;
  return true;
}

static std::string num(double x) {
  if (x == std::floor(x) && std::fabs(x) < 1e15) return fmt::format("{}", static_cast<long long>(x));
  return fmt::format("{}", x);
}

std::string Bounds::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", num(lo), num(hi), hi_open ? ")" : "]");
  if (has_lo) return fmt::format("{} {}", lo_open ? ">" : ">=", num(lo));
  if (has_hi) return fmt::format("{} {}", hi_open ? "<" : "<=", num(hi));
  return "any";
}

std::string ParamSpec::allowed() const {
  switch (kind) {
    case Kind::boolean: return "true or false";
    case Kind::text: {
      if (choices.empty()) return "any string";
      std::string s = "one of: ";
      for (std::size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
      return s;
    }
    case Kind::integer: return "an integer " + bounds.describe();
    case Kind::real: return "a number " + bounds.describe();
  }
  return "";
}

std::string ParamSpec::check(const Value& v) const {
  const bool ok_kind = (kind == Kind::boolean && std::holds_alternative<bool>(v)) ||
                       (kind == Kind::integer && std::holds_alternative<std::int64_t>(v)) ||
                       (kind == Kind::real && (std::holds_alternative<double>(v) ||
                                               std::holds_alternative<std::int64_t>(v))) ||
                       (kind == Kind::text && std::holds_alternative<std::string>(v));
  if (!ok_kind) return fmt::format("must be {}, not {} (allowed: {})", kind_name(kind), format_value(v), allowed());
  if (kind == Kind::integer || kind == Kind::real) {
    const double x = std::holds_alternative<double>(v) ? std::get<double>(v)
                                                       : static_cast<double>(std::get<std::int64_t>(v));
    if (!bounds.contains(x)) return fmt::format("{} is out of range (allowed: {})", format_value(v), allowed());
  }
  if (kind == Kind::text && !choices.empty()) {
    const auto& s = std::get<std::string>(v);
    bool found = false;
    for (const auto& c : choices) found = found || c == s;
    if (!found) return fmt::format("{} is not allowed (allowed: {})", format_value(v), allowed());
  }
  return "";
}

}  // namespace categorize
