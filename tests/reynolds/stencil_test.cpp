// The five-point operator's transpose, which the film response's reduced model uses
// instead of storing J times its basis: <y, A x> = <A^T y, x> for every x, y.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "../../framework/src/reynolds/stencil.hpp"

using hdisim::reynolds::Stencil5;

TEST(Stencil5, TransposeIsTheAdjointOnEveryGridShape) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (auto [n1, n2] : {std::pair<std::size_t, std::size_t>{1, 1}, {1, 5}, {5, 1}, {2, 2}, {7, 4}, {16, 9}}) {
    Stencil5 A;
    A.resize(n1, n2);
    // Every coefficient random, also those on the boundary that apply() ignores.
    for (auto* c : {&A.C, &A.W, &A.E, &A.S, &A.N})
      for (double& v : *c) v = u(rng);
    const std::size_t n = n1 * n2;
    std::vector<double> x(n), y(n), Ax(n), Aty(n);
    for (std::size_t k = 0; k < n; ++k) x[k] = u(rng), y[k] = u(rng);
    A.apply(x, Ax);
    A.apply_transposed(y, Aty);
    double a = 0, b = 0, scale = 0;
    for (std::size_t k = 0; k < n; ++k) {
      a += y[k] * Ax[k];
      b += Aty[k] * x[k];
      scale += std::abs(y[k] * Ax[k]);
    }
    EXPECT_NEAR(a, b, 1e-14 * (scale + 1)) << n1 << " x " << n2;
    // Unit vectors: column k of A is row k of A^T, entry by entry.
    for (std::size_t k = 0; k < n; ++k) {
      std::vector<double> e(n, 0.0), col(n), row(n);
      e[k] = 1;
      A.apply(e, col);
      for (std::size_t m = 0; m < n; ++m) {
        std::vector<double> f(n, 0.0);
        f[m] = 1;
        A.apply_transposed(f, row);
        EXPECT_DOUBLE_EQ(row[k], col[m]) << "entry (" << m << ", " << k << ") of " << n1 << " x " << n2;
      }
    }
  }
}
