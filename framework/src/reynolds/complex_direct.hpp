// UMFPACK's complex LU of a five-point operator plus a complex diagonal, A + diag(d):
// the perturbed film's operator J + s D at a complex frequency s (film_response.cpp).
// One symbolic analysis serves every shift; each factorisation is independent, so
// several may run on different threads.
#pragma once

#include <complex>
#include <memory>
#include <span>
#include <vector>

#include "csc_pattern.hpp"

namespace hdisim::reynolds {

// The layout and symbolic analysis, shared by the factorisations of one grid.
class ComplexSymbolic {
 public:
  ComplexSymbolic(std::size_t n1, std::size_t n2);
  ~ComplexSymbolic();
  ComplexSymbolic(const ComplexSymbolic&) = delete;
  ComplexSymbolic& operator=(const ComplexSymbolic&) = delete;
  const CscPattern& pattern() const { return pattern_; }
  std::size_t size() const { return n_; }
  // Analysis on the pattern's first operator (values only choose pivots' order).
  void* analyse(const std::vector<double>& Ax, const std::vector<double>& Az);

 private:
  std::size_t n_;
  CscPattern pattern_;
  void* symbolic_ = nullptr;
};

class ComplexFactor {
 public:
  // LU of A + diag(shift * d). Throws std::runtime_error when UMFPACK fails or the
  // matrix is singular.
  ComplexFactor(ComplexSymbolic& symbolic, const Stencil5& A, std::span<const double> d, std::complex<double> shift);
  ~ComplexFactor();
  ComplexFactor(const ComplexFactor&) = delete;
  ComplexFactor& operator=(const ComplexFactor&) = delete;
  // x = (A + shift diag(d))^-1 b (may alias).
  void solve(std::span<const std::complex<double>> b, std::span<std::complex<double>> x);

 private:
  const ComplexSymbolic& sym_;
  std::vector<double> Ax_, Az_, bx_, bz_, xx_, xz_;
  void* numeric_ = nullptr;
};

}  // namespace hdisim::reynolds
