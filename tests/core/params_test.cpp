#include "core/params.h"

#include <gtest/gtest.h>

using namespace categorize;

namespace {
struct P {
  double beta = 0;
  int count = 0;
  bool on = false;
  std::string surface;
};
ParamTable<P> table() {
  ParamTable<P> t;
  t.real("model.beta", &P::beta, 0.5, Bounds::open(0, 1), "1", "decay")
      .integer("count", &P::count, 20, Bounds::at_least(0), "1", "objects")
      .boolean("on", &P::on, true, "switch")
      .text("surface", &P::surface, "plain", {"striped", "plain"}, "look");
  return t;
}
}  // namespace

TEST(Params, DefaultsComeFromTheTable) {
  const P p = table().defaults();
  EXPECT_EQ(p.beta, 0.5);
  EXPECT_EQ(p.count, 20);
  EXPECT_TRUE(p.on);
  EXPECT_EQ(p.surface, "plain");
}

TEST(Params, RejectsOutOfRangeWithTheAllowedRange) {
  P p = table().defaults();
  EXPECT_EQ(table().set(p, "model.beta", 1.3), "1.3 is out of range (allowed: a number (0, 1))");
  EXPECT_EQ(table().set(p, "count", std::int64_t{-1}), "-1 is out of range (allowed: an integer >= 0)");
  EXPECT_EQ(p.beta, 0.5);
}

TEST(Params, RejectsWrongKinds) {
  P p = table().defaults();
  EXPECT_EQ(table().set(p, "count", 4.5), "must be an integer, not 4.5 (allowed: an integer >= 0)");
  EXPECT_EQ(table().set(p, "count", std::string("ten")), "must be an integer, not \"ten\" (allowed: an integer >= 0)");
  EXPECT_EQ(table().set(p, "surface", std::string("dotted")),
            "\"dotted\" is not allowed (allowed: one of: striped, plain)");
  EXPECT_EQ(table().set(p, "on", std::int64_t{1}), "must be a boolean, not 1 (allowed: true or false)");
}

TEST(Params, AcceptsAnIntegerForANumber) {
  P p = table().defaults();
  EXPECT_EQ(table().set(p, "model.beta", std::int64_t{0}), "0 is out of range (allowed: a number (0, 1))");
  ParamTable<P> t;
  t.real("x", &P::beta, 1.0, Bounds::at_least(0), "m", "");
  EXPECT_EQ(t.set(p, "x", std::int64_t{3}), "");
  EXPECT_EQ(p.beta, 3.0);
}

TEST(Params, FormatsValuesAsToml) {
  EXPECT_EQ(format_value(0.1), "0.1");
  EXPECT_EQ(format_value(2.0), "2.0");
  EXPECT_EQ(format_value(std::int64_t{7}), "7");
  EXPECT_EQ(format_value(true), "true");
  EXPECT_EQ(format_value(std::string("a\"b")), "\"a\\\"b\"");
}

TEST(Bounds, DescribesItself) {
  EXPECT_EQ(Bounds::open(0, 1).describe(), "(0, 1)");
  EXPECT_EQ(Bounds::closed(0, 255).describe(), "[0, 255]");
  EXPECT_EQ(Bounds::above(0).describe(), "> 0");
  EXPECT_EQ(Bounds::at_least(1).describe(), ">= 1");
  EXPECT_FALSE(Bounds::open(0, 1).contains(0));
  EXPECT_TRUE(Bounds::closed(0, 1).contains(0));
}
