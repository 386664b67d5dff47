// UMFPACK for the five-point Jacobian. The compressed-column pattern and the
// symbolic analysis are built once; setup() refills the values and refactorises.
#include <umfpack.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "csc_pattern.hpp"
#include "linear_solver.hpp"

namespace hdisim::reynolds {

namespace {

class DirectSolver final : public LinearSolver {
 public:
  DirectSolver(std::size_t n1, std::size_t n2) : n_(n1 * n2), pattern_(n1, n2) {
    umfpack_di_defaults(control_);
    // The Jacobian is structurally symmetric with a strong diagonal: the symmetric
    // strategy (AMD on A + A^T, diagonal pivots preferred) fills least.
    control_[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
    Ax_.assign(pattern_.nonzeros(), 0.0);
    wi_.resize(n_);
    w_.resize(5 * n_);
    b_.resize(n_);
  }
  ~DirectSolver() override {
    if (numeric_) umfpack_di_free_numeric(&numeric_);
    if (symbolic_) umfpack_di_free_symbolic(&symbolic_);
  }

  const char* name() const override { return "direct"; }

  void setup(const Stencil5& A, std::span<const double> row_scale, bool) override {
    scale_ = row_scale;
    pattern_.fill(A, Ax_);
    const int n = static_cast<int>(n_);
    if (!symbolic_) {
      const int st = umfpack_di_symbolic(n, n, pattern_.Ap.data(), pattern_.Ai.data(), Ax_.data(), &symbolic_, control_, info_);
      if (st != UMFPACK_OK) throw std::runtime_error("UMFPACK symbolic analysis failed: status " + std::to_string(st));
    }
    if (numeric_) umfpack_di_free_numeric(&numeric_);
    status_ = umfpack_di_numeric(pattern_.Ap.data(), pattern_.Ai.data(), Ax_.data(), symbolic_, &numeric_, control_, info_);
  }

  int solve(std::span<const double> b, std::span<double> x, double, bool, int) override {
    if (status_ != UMFPACK_OK) return -1;  // singular: let the caller report it
    for (std::size_t k = 0; k < n_; ++k) b_[k] = b[k] / scale_[k];
    const int st = umfpack_di_wsolve(UMFPACK_A, pattern_.Ap.data(), pattern_.Ai.data(), Ax_.data(), x.data(), b_.data(),
                                     numeric_, control_, info_, wi_.data(), w_.data());
    return st == UMFPACK_OK ? 0 : -1;
  }

 private:
  std::size_t n_;
  CscPattern pattern_;
  std::vector<int> wi_;
  std::vector<double> Ax_, w_, b_;
  std::span<const double> scale_;
  double control_[UMFPACK_CONTROL];
  double info_[UMFPACK_INFO];
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  int status_ = UMFPACK_OK;
};

}  // namespace

std::unique_ptr<LinearSolver> make_direct_solver(std::size_t n1, std::size_t n2) {
  return std::make_unique<DirectSolver>(n1, n2);
}

}  // namespace hdisim::reynolds
