#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "learn/dmp/finite_difference.hpp"

using namespace mimic;

TEST(FiniteDifference, ExactForQuarticsOnNonUniformGrids) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> step(0.02, 0.05);
  std::vector<double> t = {0};
  for (int i = 0; i < 40; ++i) t.push_back(t.back() + step(rng));
  auto f = [](double x) { return 1 - 2 * x + 3 * x * x - 0.5 * x * x * x + 0.25 * x * x * x * x; };
  auto df = [](double x) { return -2 + 6 * x - 1.5 * x * x + x * x * x; };
  auto ddf = [](double x) { return 6 - 3 * x + 3 * x * x; };
  std::vector<double> x(t.size()), d1(t.size()), d2(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) x[i] = f(t[i]);
  const Differentiator d(t);
  d.apply(x, d1, 1);
  d.apply(x, d2, 2);
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(d1[i], df(t[i]), 1e-8) << i;
    EXPECT_NEAR(d2[i], ddf(t[i]), 1e-6) << i;
  }
}

TEST(FiniteDifference, FourthOrderOnASine) {
  // Halving the step cuts the centred first-derivative error by about 16.
  auto max_error = [](int n) {
    std::vector<double> t(n), x(n), d(n);
    for (int i = 0; i < n; ++i) {
      t[i] = 2.0 * i / (n - 1);
      x[i] = std::sin(3 * t[i]);
    }
    Differentiator(t).apply(x, d, 1);
    double e = 0;
    for (int i = 2; i < n - 2; ++i) e = std::max(e, std::abs(d[i] - 3 * std::cos(3 * t[i])));
    return e;
  };
  const double ratio = max_error(61) / max_error(121);
  EXPECT_GT(ratio, 12);
  EXPECT_LT(ratio, 20);
}
