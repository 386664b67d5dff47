#include "complex_direct.hpp"

#include <umfpack.h>

#include <mutex>
#include <stdexcept>
#include <string>

namespace hdisim::reynolds {

namespace {

void defaults(double* control) {
  umfpack_zi_defaults(control);
  // As the real Jacobian's LU: structurally symmetric, strong diagonal.
  control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
  // No iterative refinement: it triples a solve's cost, and the reduced model's
  // residual check (film_response.cpp) measures the accuracy that matters.
  control[UMFPACK_IRSTEP] = 0;
}

std::mutex symbolic_mutex;  // the first factorisations may race to the analysis

}  // namespace

ComplexSymbolic::ComplexSymbolic(std::size_t n1, std::size_t n2) : n_(n1 * n2), pattern_(n1, n2) {}

ComplexSymbolic::~ComplexSymbolic() {
  if (symbolic_) umfpack_zi_free_symbolic(&symbolic_);
}

void* ComplexSymbolic::analyse(const std::vector<double>& Ax, const std::vector<double>& Az) {
  std::lock_guard<std::mutex> lock(symbolic_mutex);
  if (symbolic_) return symbolic_;
  double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
  defaults(control);
  const int n = static_cast<int>(n_);
  const int st = umfpack_zi_symbolic(n, n, pattern_.Ap.data(), pattern_.Ai.data(), Ax.data(), Az.data(), &symbolic_,
                                     control, info);
  if (st != UMFPACK_OK) {
    symbolic_ = nullptr;
    throw std::runtime_error("UMFPACK complex symbolic analysis failed: status " + std::to_string(st));
  }
  return symbolic_;
}

ComplexFactor::ComplexFactor(ComplexSymbolic& symbolic, const Stencil5& A, std::span<const double> d,
                             std::complex<double> shift)
    : sym_(symbolic) {
  const CscPattern& p = symbolic.pattern();
  p.fill(A, Ax_);
  Az_.assign(Ax_.size(), 0.0);
  for (std::size_t q = 0; q < p.nonzeros(); ++q)
    if (p.diagonal(q)) {
      const std::size_t r = p.entries[q].row;
      Ax_[q] += shift.real() * d[r];
      Az_[q] = shift.imag() * d[r];
    }
  void* sym = symbolic.analyse(Ax_, Az_);
  double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
  defaults(control);
  const int st = umfpack_zi_numeric(p.Ap.data(), p.Ai.data(), Ax_.data(), Az_.data(), sym, &numeric_, control, info);
  if (st != UMFPACK_OK) {
    if (numeric_) umfpack_zi_free_numeric(&numeric_);
    throw std::runtime_error("UMFPACK complex factorisation failed (status " + std::to_string(st) +
                             "): the perturbed film's operator is singular at this frequency");
  }
  const std::size_t n = symbolic.size();
  bx_.resize(n);
  bz_.resize(n);
  xx_.resize(n);
  xz_.resize(n);
}

ComplexFactor::~ComplexFactor() {
  if (numeric_) umfpack_zi_free_numeric(&numeric_);
}

void ComplexFactor::solve(std::span<const std::complex<double>> b, std::span<std::complex<double>> x) {
  const std::size_t n = sym_.size();
  for (std::size_t k = 0; k < n; ++k) {
    bx_[k] = b[k].real();
    bz_[k] = b[k].imag();
  }
  double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
  defaults(control);
  const CscPattern& p = sym_.pattern();
  const int st = umfpack_zi_solve(UMFPACK_A, p.Ap.data(), p.Ai.data(), Ax_.data(), Az_.data(), xx_.data(), xz_.data(),
                                  bx_.data(), bz_.data(), numeric_, control, info);
  if (st != UMFPACK_OK) throw std::runtime_error("UMFPACK complex solve failed: status " + std::to_string(st));
  for (std::size_t k = 0; k < n; ++k) x[k] = {xx_[k], xz_[k]};
}

}  // namespace hdisim::reynolds
