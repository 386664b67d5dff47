// Five-point operators on the interior nodes of a tensor grid. The Reynolds Jacobian
// of a vertex-centred control-volume scheme couples each node to its four
// neighbours only, so five arrays hold it exactly, and the aggregation multigrid
// keeps that structure on every coarse level.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "big_vector.hpp"

namespace hdisim::reynolds {

// Unknown k = j * n1 + i (i fastest). W[k] multiplies x[k-1], E[k] x[k+1],
// S[k] x[k-n1], N[k] x[k+n1]; couplings that would leave the block are zero.
struct Stencil5 {
  std::size_t n1 = 0, n2 = 0;
  BigVector<double> C, W, E, S, N;

  std::size_t size() const { return n1 * n2; }
  void resize(std::size_t a, std::size_t b);
  void set_zero();
  // y = A x
  void apply(std::span<const double> x, std::span<double> y) const;
  // y = D A x, D = diag(d)
  void apply_scaled(std::span<const double> x, std::span<const double> d, std::span<double> y) const;
  // y = A^T x
  void apply_transposed(std::span<const double> x, std::span<double> y) const;
  // Rows j0 <= j < j1 of the grid (n1 unknowns each) of y = A x, times d[k] when d
  // is not null.
  void apply_rows(const double* x, double* y, const double* d, std::size_t j0, std::size_t j1) const;
};

double dot(std::span<const double> a, std::span<const double> b);
double norm2(std::span<const double> a);

}  // namespace hdisim::reynolds
