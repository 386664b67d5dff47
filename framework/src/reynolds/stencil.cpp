#include "stencil.hpp"

#include <algorithm>
#include <cmath>

namespace hdisim::reynolds {

void Stencil5::resize(std::size_t a, std::size_t b) {
  n1 = a;
  n2 = b;
  for (auto* v : {&C, &W, &E, &S, &N}) v->assign(a * b, 0.0);
}

void Stencil5::set_zero() {
  for (auto* v : {&C, &W, &E, &S, &N}) std::fill(v->begin(), v->end(), 0.0);
}

// The first and last columns of a row have no W / E partner: they are done apart so
// that the interior loop has no branches and vectorises.
void Stencil5::apply_rows(const double* x, double* y, const double* d, std::size_t j0, std::size_t j1) const {
  const Stencil5& A = *this;
  const double *C = A.C.data(), *W = A.W.data(), *E = A.E.data(), *S = A.S.data(), *N = A.N.data();
  auto out = [&](std::size_t k, double s) { y[k] = d ? d[k] * s : s; };
  for (std::size_t j = j0; j < j1; ++j) {
    const std::size_t r = j * n1;
    const bool south = j > 0, north = j + 1 < n2;
    auto vertical = [&](std::size_t k) {
      double s = 0;
      if (south) s += S[k] * x[k - n1];
      if (north) s += N[k] * x[k + n1];
      return s;
    };
    if (n1 == 1) {
      out(r, C[r] * x[r] + vertical(r));
      continue;
    }
    out(r, C[r] * x[r] + E[r] * x[r + 1] + vertical(r));
    if (south && north) {
      for (std::size_t k = r + 1; k + 1 < r + n1; ++k)
        out(k, C[k] * x[k] + W[k] * x[k - 1] + E[k] * x[k + 1] + S[k] * x[k - n1] + N[k] * x[k + n1]);
    } else {
      for (std::size_t k = r + 1; k + 1 < r + n1; ++k)
        out(k, C[k] * x[k] + W[k] * x[k - 1] + E[k] * x[k + 1] + vertical(k));
    }
    const std::size_t k = r + n1 - 1;
    out(k, C[k] * x[k] + W[k] * x[k - 1] + vertical(k));
  }
}

void Stencil5::apply(std::span<const double> x, std::span<double> y) const {
  apply_rows(x.data(), y.data(), nullptr, 0, n2);
}

void Stencil5::apply_scaled(std::span<const double> x, std::span<const double> d, std::span<double> y) const {
  apply_rows(x.data(), y.data(), d.data(), 0, n2);
}

// Node k of A^T x takes the coefficients of its neighbours that point at k: the west
// neighbour's E, the east one's W, the south one's N and the north one's S.
void Stencil5::apply_transposed(std::span<const double> x, std::span<double> y) const {
  for (std::size_t j = 0; j < n2; ++j)
    for (std::size_t i = 0, k = j * n1; i < n1; ++i, ++k) {
      double s = C[k] * x[k];
      if (i > 0) s += E[k - 1] * x[k - 1];
      if (i + 1 < n1) s += W[k + 1] * x[k + 1];
      if (j > 0) s += N[k - n1] * x[k - n1];
      if (j + 1 < n2) s += S[k + n1] * x[k + n1];
      y[k] = s;
    }
}

double dot(std::span<const double> a, std::span<const double> b) {
  double s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

double norm2(std::span<const double> a) { return std::sqrt(dot(a, a)); }

}  // namespace hdisim::reynolds
