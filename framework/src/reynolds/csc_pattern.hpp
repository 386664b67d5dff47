// The compressed-column layout of a five-point operator on the interior nodes, for
// UMFPACK: built once per grid, then refilled from a Stencil5 at every factorisation
// (the pattern never changes).
#pragma once

#include <cstddef>
#include <vector>

#include "stencil.hpp"

namespace hdisim::reynolds {

struct CscPattern {
  enum class Src { C, W, E, S, N };
  struct Entry {
    Src src;
    std::size_t row;
  };
  std::vector<int> Ap, Ai;     // column starts, row indices
  std::vector<Entry> entries;  // where each nonzero comes from (stencil array and row)

  CscPattern(std::size_t n1, std::size_t n2) {
    const std::size_t n = n1 * n2;
    Ap.reserve(n + 1);
    Ai.reserve(5 * n);
    entries.reserve(5 * n);
    // Column c holds rows c-n1 (their N), c-1 (E), c (C), c+1 (W), c+n1 (S), ascending.
    Ap.push_back(0);
    for (std::size_t c = 0; c < n; ++c) {
      const std::size_t i = c % n1, j = c / n1;
      auto add = [&](std::size_t r, Src s) {
        Ai.push_back(static_cast<int>(r));
        entries.push_back({s, r});
      };
      if (j > 0) add(c - n1, Src::N);
      if (i > 0) add(c - 1, Src::E);
      add(c, Src::C);
      if (i + 1 < n1) add(c + 1, Src::W);
      if (j + 1 < n2) add(c + n1, Src::S);
      Ap.push_back(static_cast<int>(Ai.size()));
    }
  }

  std::size_t nonzeros() const { return Ai.size(); }
  bool diagonal(std::size_t q) const { return entries[q].src == Src::C; }

  // The values of `A` in this layout.
  void fill(const Stencil5& A, std::vector<double>& Ax) const {
    Ax.resize(entries.size());
    for (std::size_t q = 0; q < entries.size(); ++q) {
      const Entry& e = entries[q];
      const auto& v = e.src == Src::C ? A.C : e.src == Src::W ? A.W : e.src == Src::E ? A.E : e.src == Src::S ? A.S : A.N;
      Ax[q] = v[e.row];
    }
  }
};

}  // namespace hdisim::reynolds
