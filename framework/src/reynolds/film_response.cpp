#include "hdisim/reynolds/film_response.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "film_response_impl.hpp"
#include "parallel.hpp"

namespace hdisim {

using cd = std::complex<double>;

namespace {

// y = J x for a real five-point operator and a real vector.
void apply(const reynolds::Stencil5& J, const double* x, double* y) {
  J.apply(std::span<const double>(x, J.size()), std::span<double>(y, J.size()));
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

namespace {

// The factorisations and solves run one after another, not side by side: UMFPACK
// called from two threads at once (it calls BLAS; Debian's OpenBLAS) gave factors
// that differ from run to run. At 129^2 on the seed slider the basis then took 251 to
// 457 vectors and 6 to 11 shifts where one thread always takes 142 and 5, in half the
// time (tests/modes/modes_test.cpp, "TheSameCaseGivesTheSameModes").
// Expansion points whose LU is kept (each ~75 MB at 257 x 257): the oldest beyond
// this lose theirs and take no more coefficients.
constexpr std::size_t kKeptFactors = 8;
constexpr int kMaxMoments = 10;

// The products over the basis's n rows go by fixed blocks of rows, whichever team
// member takes a block, and sums over blocks are added in block order: results are
// bitwise the same for any team size (as the solver's, parallel.hpp).
constexpr Eigen::Index kRowBlock = 8192;

Eigen::Index row_blocks(Eigen::Index n) { return (n + kRowBlock - 1) / kRowBlock; }

}  // namespace

Eigen::MatrixXd FilmResponse::Impl::inner(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                          const Eigen::Ref<const Eigen::MatrixXd>& B) const {
  const Eigen::Index nb = row_blocks(A.rows());
  std::vector<Eigen::MatrixXd> part(static_cast<std::size_t>(nb));
  team->for_each(std::size_t(nb), [&](std::size_t b0, std::size_t b1) {
    for (std::size_t b = b0; b < b1; ++b) {
      const Eigen::Index i0 = Eigen::Index(b) * kRowBlock, m = std::min(kRowBlock, A.rows() - i0);
      part[b].noalias() = A.middleRows(i0, m).transpose() * B.middleRows(i0, m);
    }
  });
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(A.cols(), B.cols());
  for (const auto& p : part) sum += p;
  return sum;
}

void FilmResponse::Impl::subtract_product(Eigen::Ref<Eigen::MatrixXd> C, const Eigen::Ref<const Eigen::MatrixXd>& A,
                                          const Eigen::Ref<const Eigen::MatrixXd>& M) const {
  team->for_each(std::size_t(row_blocks(A.rows())), [&](std::size_t b0, std::size_t b1) {
    for (std::size_t b = b0; b < b1; ++b) {
      const Eigen::Index i0 = Eigen::Index(b) * kRowBlock, m = std::min(kRowBlock, A.rows() - i0);
      C.middleRows(i0, m).noalias() -= A.middleRows(i0, m) * M;
    }
  });
}

void FilmResponse::Impl::project_out(Eigen::Ref<Eigen::MatrixXd> W, const Eigen::Ref<const Eigen::MatrixXd>& Q) const {
  subtract_product(W, Q, inner(Q, W));
}

void FilmResponse::Impl::add_shifts(const std::vector<cd>& s_new) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t first = expansion.size();
  for (const cd& s : s_new) {
    expansion.emplace_back();
    expansion.back().s = s;
  }
  for (std::size_t k = first; k < expansion.size(); ++k)
    expansion[k].lu = std::make_unique<reynolds::ComplexFactor>(*symbolic, J, D, expansion[k].s);
  std::vector<std::size_t> fresh;
  for (std::size_t k = first; k < expansion.size(); ++k) fresh.push_back(k);
  wall_s += seconds_since(t0);
  add_moments(fresh, 2);
  // Release the oldest factors beyond the budget.
  std::size_t kept = 0;
  for (std::size_t k = expansion.size(); k-- > 0;)
    if (expansion[k].lu && ++kept > kKeptFactors) expansion[k].lu.reset();
}

void FilmResponse::Impl::add_moments(const std::vector<std::size_t>& which, int more) {
  const auto t0 = std::chrono::steady_clock::now();
  // Taylor coefficients of x(s) = -(J + sD)^-1 (Ra + sG) about s_k, with A = J + s_k D:
  //   A x_0 = -(Ra + s_k G),  A x_1 = -(G + D x_0),  A x_j = -D x_(j-1)  (j >= 2).
  std::vector<std::vector<Eigen::VectorXcd>> got(which.size());
  for (std::size_t w = 0; w < which.size(); ++w) {
    Shift& e = expansion[which[w]];
    std::vector<cd> b(n);
    for (int step = 0; step < more && e.moments < kMaxMoments; ++step, ++e.moments)
      for (int c = 0; c < 3; ++c) {
        std::vector<cd>& x = e.last[std::size_t(c)];
        if (e.moments == 0) {
          x.resize(n);
          for (std::size_t q = 0; q < n; ++q) b[q] = -(Ra[c][q] + e.s * G[c][q]);
        } else {
          for (std::size_t q = 0; q < n; ++q) b[q] = -((e.moments == 1 ? G[c][q] : 0.0) + D[q] * x[q]);
        }
        e.lu->solve(b, x);
        got[w].push_back(Eigen::Map<const Eigen::VectorXcd>(x.data(), Eigen::Index(n)));
      }
  }
  std::vector<Eigen::VectorXd> vectors;
  for (std::size_t w = 0; w < which.size(); ++w)
    for (const auto& v : got[w]) {
      vectors.push_back(v.real());
      if (expansion[which[w]].s.imag() != 0) vectors.push_back(v.imag());
    }
  wall_s += seconds_since(t0);
  extend(std::move(vectors));
}

FilmResponse::Impl::Basis::~Basis() {
  if (p_) reynolds::HugePageAllocator<double>().deallocate(p_, std::size_t(rows_ * cap_));
}

void FilmResponse::Impl::Basis::reserve(Eigen::Index rows, Eigen::Index cols, Eigen::Index used) {
  if (cols <= cap_ && rows == rows_) return;
  reynolds::HugePageAllocator<double> alloc;
  double* grown = alloc.allocate(std::size_t(rows * cols));
  if (used > 0) std::copy(p_, p_ + used * rows, grown);
  if (p_) alloc.deallocate(p_, std::size_t(rows_ * cap_));
  p_ = grown;
  rows_ = rows;
  cap_ = cols;
}

void FilmResponse::Impl::extend(std::vector<Eigen::VectorXd> add) {
  const auto t0 = std::chrono::steady_clock::now();
  // Block classical Gram-Schmidt, twice, in chunks of a few vectors: each chunk against
  // the basis so far (matrix products over V), then vector by vector within the chunk
  // (matrix-vector products over a chunk that stays in cache; done over a whole block
  // of ~60 vectors these passes cost more than everything else). Parts that the basis
  // already spans to 1e-10 are dropped (the higher Taylor coefficients soon are).
  constexpr Eigen::Index kChunk = 12;
  const Eigen::Index r0 = r;
  Eigen::MatrixXd W(n, Eigen::Index(add.size()));
  Eigen::Index w = 0;
  for (auto& v : add) {
    const double norm0 = v.norm();
    if (norm0 > 0 && std::isfinite(norm0)) W.col(w++) = v / norm0;
  }
  if (basis.capacity() < r0 + w) {
    const Eigen::Index usual = Eigen::Index(std::min(opt.max_shifts, 8)) * kMaxMoments * 6;
    basis.reserve(Eigen::Index(n), std::max({usual, 2 * basis.capacity(), r0 + w}), r0);
  }
  for (Eigen::Index c0 = 0; c0 < w; c0 += kChunk) {
    auto Wc = W.middleCols(c0, std::min(kChunk, w - c0));
    const Eigen::Index rb = r;
    for (int pass = 0; pass < 2 && rb > 0; ++pass) project_out(Wc, V());
    for (Eigen::Index j = 0; j < Wc.cols(); ++j) {
      auto v = basis.cols(r, 1).col(0);
      v = Wc.col(j);
      const double before = v.norm();
      const auto chunk = basis.cols(rb, r - rb);
      for (int pass = 0; pass < 2 && r > rb; ++pass) project_out(v, chunk);
      // Against the whole basis before the chunk once more when the chunk's own
      // projection took most of it (the first passes were then not enough).
      if (v.norm() < 0.5 * before && rb > 0) project_out(v, basis.cols(0, rb));
      const double left = v.norm();
      if (left < 1e-10) continue;
      v /= left;
      ++r;
    }
  }
  project(r0);
  shifts.clear();
  for (const Shift& e : expansion) shifts.push_back(e.s);
  make_schur_form();
  wall_s += seconds_since(t0);
}

void FilmResponse::Impl::project(Eigen::Index r0) {
  // Only the new rows and columns, in two products: V^T [J Vn, J^T Vn, D Vn] gives
  // Jr's new columns, its new rows (Vn^T J V = (V^T J^T Vn)^T) and Dr's new columns;
  // Vn^T [Ra G rows] gives Br, Gr and Cr.
  const Eigen::Index k = r - r0;
  const auto Vn = basis.cols(r0, k);
  Eigen::MatrixXd Z(n, 3 * k);
  for (Eigen::Index j = 0; j < k; ++j) {
    const std::span<const double> v(Vn.col(j).data(), n);
    J.apply(v, std::span<double>(Z.col(j).data(), n));
    J.apply_transposed(v, std::span<double>(Z.col(k + j).data(), n));
    for (std::size_t q = 0; q < n; ++q) Z(Eigen::Index(q), 2 * k + j) = D[q] * v[q];
  }
  const Eigen::MatrixXd P = inner(V(), Z);  // r x 3k
  ss.Jr.conservativeResize(r, r);
  ss.Dr.conservativeResize(r, r);
  ss.Jr.rightCols(k) = P.leftCols(k);
  ss.Jr.bottomLeftCorner(k, r0) = P.block(0, k, r0, k).transpose();
  ss.Dr.rightCols(k) = P.rightCols(k);
  ss.Dr.bottomLeftCorner(k, r0) = P.block(0, 2 * k, r0, k).transpose();
  if (RaG.cols() == 0) {
    RaG.resize(Eigen::Index(n), 12);
    for (int c = 0; c < 3; ++c) {
      RaG.col(c) = Eigen::Map<const Eigen::VectorXd>(Ra[c].data(), Eigen::Index(n));
      RaG.col(3 + c) = Eigen::Map<const Eigen::VectorXd>(G[c].data(), Eigen::Index(n));
    }
    for (int row = 0; row < 6; ++row) RaG.col(6 + row) = Eigen::Map<const Eigen::VectorXd>(rows[row].data(), Eigen::Index(n));
  }
  const Eigen::MatrixXd Q = inner(Vn, RaG);  // k x 12
  ss.Br.conservativeResize(r, 3);
  ss.Gr.conservativeResize(r, 3);
  ss.Cr.conservativeResize(6, r);
  ss.Br.bottomRows(k) = Q.leftCols(3);
  ss.Gr.bottomRows(k) = Q.middleCols(3, 3);
  ss.Cr.rightCols(k) = Q.rightCols(6).transpose();
  ss.Fa = Fa;
}

long FilmResponse::Impl::nearest(cd s) const {
  long best = -1;
  double dist = INFINITY;
  for (std::size_t k = 0; k < expansion.size(); ++k) {
    const Shift& e = expansion[k];
    if (!e.lu || e.moments >= kMaxMoments) continue;
    const double d = std::abs(std::log(std::abs(s) / std::abs(e.s))) + std::abs(std::arg(s) - std::arg(e.s));
    if (d < dist) {
      dist = d;
      best = long(k);
    }
  }
  return dist < std::log(3.0) ? best : -1;
}

bool FilmResponse::Impl::refine(cd s) {
  bool added = false;
  for (int round = 0; round < 3 && residual(s) > opt.tolerance; ++round) {
    const long k = nearest(s);
    if (k >= 0 && round < 2) {
      add_moments({std::size_t(k)}, 2);
    } else {
      if (int(expansion.size()) >= opt.max_shifts) break;
      add_shifts({s});
    }
    added = true;
  }
  return added;
}

void FilmResponse::Impl::make_schur_form() {
  const Eigen::LLT<Eigen::MatrixXd> Dl(ss.Dr);
  const Eigen::MatrixXd Lm = Dl.matrixL();
  // A = L^-1 Jr L^-T
  const Eigen::MatrixXd LiJ = Lm.triangularView<Eigen::Lower>().solve(ss.Jr);
  const Eigen::MatrixXd A = Lm.triangularView<Eigen::Lower>().solve(LiJ.transpose()).transpose();
  const Eigen::ComplexSchur<Eigen::MatrixXcd> schur(A.cast<cd>());
  R = schur.matrixT();
  const Eigen::MatrixXcd& U = schur.matrixU();
  X = Lm.transpose().triangularView<Eigen::Upper>().solve(U.real()).cast<cd>() +
      cd(0, 1) * Lm.transpose().triangularView<Eigen::Upper>().solve(U.imag()).cast<cd>();
  PB = U.adjoint() * Lm.triangularView<Eigen::Lower>().solve(ss.Br).cast<cd>();
  PG = U.adjoint() * Lm.triangularView<Eigen::Lower>().solve(ss.Gr).cast<cd>();
  CX = ss.Cr.cast<cd>() * X;
}

Eigen::MatrixXcd FilmResponse::Impl::triangular(cd s) const {
  Eigen::MatrixXcd T = R;
  T.diagonal().array() += s;
  Eigen::MatrixXcd b = PB + s * PG;
  T.triangularView<Eigen::Upper>().solveInPlace(b);
  return b;
}

FilmLoads FilmResponse::Impl::reduced_loads(cd s) const {
  const Eigen::MatrixXcd y = -(CX * triangular(s));
  FilmLoads L;
  for (int row = 0; row < 6; ++row)
    for (int c = 0; c < 3; ++c) L(row, c) = y(row, c) + Fa(row, c);
  return L;
}

Eigen::MatrixXcd FilmResponse::Impl::reduced(cd s) const { return -(X * triangular(s)); }

double FilmResponse::Impl::residual(cd s) const {
  // (J + sD) V x + Ra + s G per attitude column, D diagonal: the six real and
  // imaginary parts in one pass over V, then J applied to each.
  const Eigen::MatrixXcd x = reduced(s);
  Eigen::MatrixXd xs(r, 6);
  xs.leftCols(3) = x.real();
  xs.rightCols(3) = x.imag();
  Eigen::MatrixXd Vx = Eigen::MatrixXd::Zero(Eigen::Index(n), 6);
  subtract_product(Vx, V(), -xs);
  Eigen::MatrixXd JVx(Eigen::Index(n), 6);
  for (int c = 0; c < 6; ++c) apply(J, Vx.col(c).data(), JVx.col(c).data());
  const Eigen::Map<const Eigen::VectorXd> Dm(D.data(), Eigen::Index(n));
  const double sr = s.real(), si = s.imag();
  double worst = 0;
  for (int c = 0; c < 3; ++c) {
    const Eigen::Map<const Eigen::VectorXd> ra(Ra[c].data(), Eigen::Index(n)), g(G[c].data(), Eigen::Index(n));
    const auto Vr = Vx.col(c), Vi = Vx.col(3 + c);
    const double re = (JVx.col(c) + Dm.cwiseProduct(sr * Vr - si * Vi) + ra + sr * g).squaredNorm();
    const double im = (JVx.col(3 + c) + Dm.cwiseProduct(sr * Vi + si * Vr) + si * g).squaredNorm();
    const double bn = std::sqrt((ra + sr * g).squaredNorm() + (si * g).squaredNorm());
    if (bn > 0) worst = std::max(worst, std::sqrt(re + im) / bn);
  }
  return worst;
}

FilmLoads FilmResponse::Impl::loads_of(const Eigen::MatrixXcd& P) const {
  FilmLoads L;
  for (int row = 0; row < 6; ++row) {
    const Eigen::Map<const Eigen::VectorXd> w(rows[row].data(), Eigen::Index(n));
    for (int c = 0; c < 3; ++c) L(row, c) = w.cast<cd>().dot(P.col(c)) + Fa(row, c);
  }
  return L;
}

void FilmResponse::Impl::build() {
  if (!(opt.f_min_Hz > 0) || !(opt.f_max_Hz > opt.f_min_Hz))
    throw std::invalid_argument("film response: the band needs 0 < f_min_Hz < f_max_Hz");
  // One shift per decade (at least the two ends and the middle), each with the
  // solution and its first derivative; where a midpoint between neighbours (in log f)
  // has a residual above the tolerance, both neighbours get two more Taylor
  // coefficients (a few solves with their kept LUs), and once they have their fill, a
  // shift is placed at the midpoint (docs/physics/modes.md).
  const double decades = std::log10(opt.f_max_Hz / opt.f_min_Hz);
  const int count = std::max(3, int(std::ceil(decades)) + 1);
  std::vector<cd> s;
  for (int k = 0; k < count; ++k) s.push_back(cd(0, 2 * M_PI * opt.f_min_Hz * std::pow(10.0, decades * k / (count - 1))));
  add_shifts(s);
  for (int round = 0; round < 4 * kMaxMoments; ++round) {
    std::vector<std::size_t> order(expansion.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return std::abs(expansion[a].s) < std::abs(expansion[b].s);
    });
    std::vector<std::size_t> grow;
    std::vector<cd> place;
    for (std::size_t k = 0; k + 1 < order.size(); ++k) {
      const Shift &a = expansion[order[k]], &b = expansion[order[k + 1]];
      if (a.s.real() != 0 || b.s.real() != 0) continue;  // shifts off the axis (modes) bound no interval
      const cd mid(0, std::sqrt(a.s.imag() * b.s.imag()));
      if (residual(mid) <= opt.tolerance) continue;
      bool more = false;
      for (std::size_t e : {order[k], order[k + 1]})
        if (expansion[e].lu && expansion[e].moments < kMaxMoments) {
          grow.push_back(e);
          more = true;
        }
      if (!more) place.push_back(mid);
    }
    std::sort(grow.begin(), grow.end());
    grow.erase(std::unique(grow.begin(), grow.end()), grow.end());
    if (grow.empty() && place.empty()) return;
    if (!grow.empty()) add_moments(grow, 2);
    if (!place.empty()) {
      if (int(expansion.size()) >= opt.max_shifts) return;
      if (int(expansion.size() + place.size()) > opt.max_shifts) place.resize(std::size_t(opt.max_shifts) - expansion.size());
      add_shifts(place);
    }
  }
}

FilmResponse::FilmResponse() = default;
FilmResponse::~FilmResponse() = default;
FilmResponse::FilmResponse(FilmResponse&&) noexcept = default;
FilmResponse& FilmResponse::operator=(FilmResponse&&) noexcept = default;
FilmResponse::FilmResponse(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

FilmLoads FilmResponse::loads(cd s) const { return impl_->reduced_loads(s); }

FilmLoads FilmResponse::exact_loads(cd s) const {
  Impl& m = *impl_;
  reynolds::ComplexFactor lu(*m.symbolic, m.J, m.D, s);
  Eigen::MatrixXcd P(Eigen::Index(m.n), 3);
  std::vector<cd> b(m.n), x(m.n);
  for (int c = 0; c < 3; ++c) {
    for (std::size_t q = 0; q < m.n; ++q) b[q] = -(m.Ra[c][q] + s * m.G[c][q]);
    lu.solve(b, x);
    for (std::size_t q = 0; q < m.n; ++q) P(Eigen::Index(q), c) = x[q];
  }
  return m.loads_of(P);
}

std::vector<cd> FilmResponse::pressure_load_by_node(cd s, const Eigen::Vector3cd& a, const Eigen::Vector3cd& w) const {
  const Impl& m = *impl_;
  const Eigen::VectorXcd xa = m.reduced(s) * a;
  Eigen::MatrixXd xs(m.r, 2);
  xs.col(0) = xa.real();
  xs.col(1) = xa.imag();
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(Eigen::Index(m.n), 2);
  m.subtract_product(P, m.V(), -xs);
  std::vector<cd> out(m.grid_nodes, cd(0.0));
  for (std::size_t k = 0; k < m.n; ++k) {
    const cd weight = w[0] * m.rows[0][k] + w[1] * m.rows[1][k] + w[2] * m.rows[2][k];
    out[m.node[k]] = weight * cd(P(Eigen::Index(k), 0), P(Eigen::Index(k), 1));
  }
  return out;
}

double FilmResponse::residual(cd s) const { return impl_->residual(s); }
void FilmResponse::add_shift(cd s) { impl_->add_shifts({s}); }
bool FilmResponse::refine_at(cd s) { return impl_->refine(s); }
const FilmResponse::StateSpace& FilmResponse::state_space() const { return impl_->ss; }
const std::vector<cd>& FilmResponse::shifts() const { return impl_->shifts; }
int FilmResponse::basis_size() const { return int(impl_->r); }
double FilmResponse::tolerance() const { return impl_->opt.tolerance; }
double FilmResponse::build_wall_s() const { return impl_->wall_s; }

}  // namespace hdisim
