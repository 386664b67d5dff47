// The multigrid's coarsening: why aggregates are split boxes is in multigrid.cpp.
#include "multigrid_levels.hpp"

namespace hdisim::reynolds::multigrid_detail {

// Groups of nodes sharing a box of boxes, split into connected parts under strong
// couplings. Strength is symmetric, -(a_ij + a_ji) / (2 sqrt(a_ii a_jj)), and a
// coupling is strong when it is at least beta times the strongest of both ends.
void Coarsening::aggregate(MgLevel& f, MgLevel& c) {
  const std::size_t n = f.n;
  fit(f.agg, n);
  fit(smax_, n);
  fit(parent_, n);
  for (std::size_t i = 0; i < n; ++i) {
    double m = 0;
    const double di = diag(f, i);
    row(f, i, [&](std::size_t j, double a) { m = std::max(m, strength(f, i, j, a, di)); });
    smax_[i] = m;
    parent_[i] = static_cast<Index>(i);
  }
  // beta = 0.1 measured best on the femto sample (513^2: 50 FGMRES iterations for
  // a cold solve against 57 at 0.25 and 65 at 0.05; coarsening 3.6 x per level).
  const double beta = 0.1;
  auto find = [&](Index i) {
    while (parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Index gx = f.bx[i] / 2, gy = f.by[i] / 2;
    const double di = diag(f, i);
    row(f, i, [&](std::size_t j, double a) {
      if (j < i || f.bx[j] / 2 != gx || f.by[j] / 2 != gy) return;
      const double s = strength(f, i, j, a, di);
      if (s > 0 && s >= beta * smax_[i] && s >= beta * smax_[j]) {
        const Index ri = find(static_cast<Index>(i)), rj = find(static_cast<Index>(j));
        if (ri != rj) parent_[std::max(ri, rj)] = std::min(ri, rj);
      }
    });
  }
  // Number the parts in order of their group (row by row), so coarse Gauss-Seidel
  // still sweeps roughly in x order.
  Index gnx = 0, gny = 0;
  for (std::size_t i = 0; i < n; ++i) {
    gnx = std::max(gnx, f.bx[i] / 2 + 1);
    gny = std::max(gny, f.by[i] / 2 + 1);
  }
  fit(order_, n);
  fit(count_, static_cast<std::size_t>(gnx) * gny + 1);
  std::fill(count_.begin(), count_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) ++count_[(f.by[i] / 2) * gnx + f.bx[i] / 2 + 1];
  for (std::size_t g = 1; g < count_.size(); ++g) count_[g] += count_[g - 1];
  for (std::size_t i = 0; i < n; ++i) order_[count_[(f.by[i] / 2) * gnx + f.bx[i] / 2]++] = static_cast<Index>(i);
  std::fill(f.agg.begin(), f.agg.end(), -1);
  Index nc = 0;
  c.bx.clear();
  c.by.clear();
  for (std::size_t q = 0; q < n; ++q) {
    const Index i = order_[q], r = find(i);
    if (f.agg[r] < 0) {
      f.agg[r] = nc++;
      c.bx.push_back(f.bx[r] / 2);
      c.by.push_back(f.by[r] / 2);
    }
    f.agg[i] = f.agg[r];
  }
  c.n = static_cast<std::size_t>(nc);
  c.A5 = nullptr;
}

double Coarsening::strength(const MgLevel& f, std::size_t i, std::size_t j, double aij, double di) const {
  const double dj = diag(f, j);
  if (!(di > 0) || !(dj > 0)) return 0;
  const double aji = entry(f, j, i);
  return -(aij + aji) / (2.0 * std::sqrt(di * dj));
}

// Coarse operator of piecewise-constant interpolation and summing restriction.
void Coarsening::galerkin(const MgLevel& f, MgLevel& c, std::span<const double> weights) {
  const std::size_t n = f.n, nc = c.n;
  // Members of each aggregate, by counting sort.
  fit(mptr_, nc + 1);
  fit(members_, n);
  std::fill(mptr_.begin(), mptr_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) ++mptr_[f.agg[i] + 1];
  for (std::size_t I = 0; I < nc; ++I) mptr_[I + 1] += mptr_[I];
  fit(fillpos_, nc);
  for (std::size_t I = 0; I < nc; ++I) fillpos_[I] = mptr_[I];
  for (std::size_t i = 0; i < n; ++i) members_[fillpos_[f.agg[i]]++] = static_cast<Index>(i);
  Csr& A = c.A;
  fit(A.ptr, nc + 1);
  fit(A.mid, nc);
  fit(A.diag, nc);
  A.col.clear();
  A.val.clear();
  fit(marker_, nc);
  std::fill(marker_.begin(), marker_.end(), -1);
  A.ptr[0] = 0;
  for (std::size_t I = 0; I < nc; ++I) {
    double d = 0;
    const Index start = static_cast<Index>(A.col.size());
    for (Index q = mptr_[I]; q < mptr_[I + 1]; ++q) {
      const std::size_t i = static_cast<std::size_t>(members_[q]);
      const bool weighted = f.A5 && !weights.empty();
      d += weighted ? diag(f, i) * weights[i] : diag(f, i);
      row(f, i, [&](std::size_t j, double a) {
        if (weighted) a *= weights[j];
        const Index J = f.agg[j];
        if (static_cast<std::size_t>(J) == I) {
          d += a;
        } else if (marker_[J] < start) {
          marker_[J] = static_cast<Index>(A.col.size());
          A.col.push_back(J);
          A.val.push_back(a);
        } else {
          A.val[marker_[J]] += a;
        }
      });
    }
    A.diag[I] = d;
    const Index end = static_cast<Index>(A.col.size());
    Index lo = start, hi = end;
    while (lo < hi) {
      if (static_cast<std::size_t>(A.col[lo]) < I) {
        ++lo;
      } else {
        --hi;
        std::swap(A.col[lo], A.col[hi]);
        std::swap(A.val[lo], A.val[hi]);
      }
    }
    A.mid[I] = lo;
    A.ptr[I + 1] = end;
  }
}

}  // namespace hdisim::reynolds::multigrid_detail
