#include "hdisim/signal/damped_modes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

namespace hdisim::signal {

double DampedMode::damping_ratio() const {
  const double w = 2 * M_PI * f_Hz;
  return -growth_rate_1_s / std::hypot(w, growth_rate_1_s);
}

std::vector<DampedMode> damped_modes(std::span<const double> y, double dt_s, int order) {
  const Eigen::Index N = Eigen::Index(y.size());
  if (order < 1 || N < 3 * order)
    throw std::invalid_argument("damped_modes: need at least 3 x order samples (" + std::to_string(N) + " for order " +
                                std::to_string(order) + ")");
  for (Eigen::Index k = 0; k < N; ++k)
    if (!std::isfinite(y[std::size_t(k)]))
      throw std::invalid_argument("damped_modes: sample " + std::to_string(k) + " is not finite");
  // Hankel matrix with pencil parameter L = N/3 (the noise-robust choice of Hua &
  // Sarkar), its dominant right singular subspace, and the shift between its rows.
  const Eigen::Index L = N / 3, rows = N - L;
  Eigen::MatrixXd H(rows, L + 1);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j <= L; ++j) H(i, j) = y[std::size_t(i + j)];
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(H, Eigen::ComputeThinV);
  const Eigen::MatrixXd V = svd.matrixV().leftCols(order);
  const Eigen::MatrixXd V1 = V.topRows(L), V2 = V.bottomRows(L);
  const Eigen::MatrixXd A = V1.completeOrthogonalDecomposition().pseudoInverse() * V2;
  const Eigen::VectorXcd z = Eigen::EigenSolver<Eigen::MatrixXd>(A.transpose(), false).eigenvalues();
  // Residues by least squares on the samples.
  Eigen::MatrixXcd Z(N, order);
  for (Eigen::Index k = 0; k < N; ++k)
    for (int i = 0; i < order; ++i) Z(k, i) = std::pow(z[i], double(k));
  Eigen::VectorXcd yc(N);
  for (Eigen::Index k = 0; k < N; ++k) yc[k] = y[std::size_t(k)];
  const Eigen::VectorXcd R = Z.colPivHouseholderQr().solve(yc);
  std::vector<DampedMode> out;
  for (int i = 0; i < order; ++i) {
    const std::complex<double> s = std::log(z[i]) / dt_s;
    if (!(s.imag() > 0)) continue;
    out.push_back({s.imag() / (2 * M_PI), s.real(), 2 * std::abs(R[i])});
  }
  std::sort(out.begin(), out.end(), [](const DampedMode& a, const DampedMode& b) { return a.amplitude > b.amplitude; });
  return out;
}

}  // namespace hdisim::signal
