#include "core/hash.h"
#include "core/random.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace categorize;

TEST(Random, SameSeedSameStream) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_NE(x, c.next());
  }
}

TEST(Random, PinnedValues) {
  // pins the generator: a change here changes every golden file
  Rng r(1);
  EXPECT_EQ(r.next(), 14233695028433725123ull);
  EXPECT_EQ(trial_seed(1, 0), trial_seed(1, 0));
  EXPECT_NE(trial_seed(1, 0), trial_seed(1, 1));
  EXPECT_NE(trial_seed(1, 0), trial_seed(2, 0));
}

TEST(Random, UniformAndNormalMoments) {
  Rng r(7);
  double s = 0, s2 = 0, n = 0, n2 = 0;
  const int count = 200000;
  for (int i = 0; i < count; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    s += u;
    s2 += u * u;
    const double z = r.normal();
    n += z;
    n2 += z * z;
  }
  EXPECT_NEAR(s / count, 0.5, 0.005);
  EXPECT_NEAR(s2 / count - 0.25, 1.0 / 12, 0.002);
  EXPECT_NEAR(n / count, 0.0, 0.01);
  EXPECT_NEAR(n2 / count, 1.0, 0.01);
}

TEST(Random, BelowIsInRangeAndCoversIt) {
  Rng r(3);
  int seen[5] = {};
  for (int i = 0; i < 1000; ++i) {
    const auto k = r.below(5);
    ASSERT_LT(k, 5u);
    ++seen[k];
  }
  for (int k : seen) EXPECT_GT(k, 150);
}

TEST(Hash, Fnv1aKnownValue) {
  EXPECT_EQ(Fnv1a().text("a").digest(), 0xAF63DC4C8601EC8Cull);
  EXPECT_EQ(Fnv1a().digest(), 0xCBF29CE484222325ull);
}
