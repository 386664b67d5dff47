// The contact patch: a uniform grid of rectangular cells on an elastic half-space
// pressed by a rigid surface. The surface deflection under piecewise-constant cell
// pressures uses Love's coefficients convolved by FFT on a zero-padded grid (DC-FFT:
// Liu, Wang & Liu, Wear 243:101-111, 2000); the contact problem is solved by the
// constrained conjugate gradient of Polonsky & Keer (Wear 231:206-219, 1999). One
// iteration is two convolutions, O(N log N). See docs/physics/contact.md.
#pragma once

#include <cstddef>
#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace hdisim::ic {

// FFTW planning: `estimate` plans at once; `measure` times candidate algorithms at
// construction (about a second for a 512 x 512 transform the first time in a process,
// then reused) for faster transforms.
enum class FftPlanning { estimate, measure };

struct SolveOptions {
  double tolerance = 1e-8;  // on SolveReport::residual
  int max_iterations = 500;
  // Iterate on a sub-patch around the contact when that is well under the patch (the
  // answer is checked, and finished if need be, on the whole patch).
  bool window = true;
};

struct SolveReport {
  int iterations = 0;
  // The largest violation of the contact conditions (|gap| where p > 0, -gap where the
  // surfaces overlap with p = 0) over the largest rigid interference: the solution is
  // exact for a rigid gap changed by at most residual * interference.
  double residual = 0;
  bool converged = true;  // false: stopped at the iteration cap (or could not descend further)
  // Cells of the sub-patch the iterations ran on (SolveOptions::window), 0 if they
  // ended on the whole patch.
  std::size_t window_cells = 0;
};

class ElasticPatch {
 public:
  // nx x ny cells of dx x dy (cell (i, j) is j*nx + i), combined modulus e_star; the
  // transforms on `threads` threads.
  ElasticPatch(std::size_t nx, std::size_t ny, double dx_m, double dy_m, double e_star_Pa,
               FftPlanning planning = FftPlanning::estimate, int threads = 1);
  ~ElasticPatch();
  ElasticPatch(const ElasticPatch&) = delete;
  ElasticPatch& operator=(const ElasticPatch&) = delete;

  std::size_t nx() const { return nx_; }
  std::size_t ny() const { return ny_; }
  std::size_t size() const { return nx_ * ny_; }
  double dx_m() const { return dx_; }
  double dy_m() const { return dy_; }
  double e_star_Pa() const { return e_star_; }

  // u = K p: deflection at the cell centres (m, positive away from the rigid surface)
  // from cell pressures p (Pa). Allocates nothing.
  void deflect(std::span<const double> p_Pa, std::span<double> u_m);
  // Deflection of a cell's centre per unit pressure on that cell alone (m/Pa).
  double self_compliance() const { return self_compliance_; }

  // Solves p >= 0, g >= 0, p g = 0 with g = rigid_gap + K p (per cell), starting from
  // the pressure of the previous solve (the warm start; from a local estimate when
  // that is zero). Allocates nothing, but for a sub-patch of a size not met before.
  SolveReport solve(std::span<const double> rigid_gap_m, const SolveOptions& options);

  std::span<const double> pressure_Pa() const { return p_; }
  std::span<const double> deflection_m() const { return u_; }
  // Replaces the warm start; the deflection follows.
  void set_pressure(std::span<const double> p_Pa);

  double force_N() const;            // sum p dx dy
  double contact_area_m2() const;    // cells with p > 0, times dx dy
  double max_pressure_Pa() const;

 private:
  // Projected cells corrected column by column (each costs about 1/40 of a convolution).
  static constexpr std::size_t kSparseCuts = 32;
  // The solver's updates of the deflection are convolved in single precision, with a
  // rounding error of at most kSingle of their largest value; u is recomputed in
  // double when the violation comes within kRefresh of the accumulated bound.
  static constexpr double kSingle = 1e-6, kRefresh = 10;
  // The windowed solve: the iterations run on a sub-patch (a patch of its own) around
  // the loaded and overlapping cells, when it has at most kWindowShare of the cells;
  // at most kWindowCache sub-patch sizes are kept, and kWindowAttempts enlargements
  // tried when the answer violates the conditions outside. docs/physics/contact.md,
  // "Windowed solve".
  static constexpr double kWindowShare = 0.6;
  static constexpr std::size_t kWindowCache = 4;
  static constexpr int kWindowAttempts = 3;
  struct Fft;
  struct Window;
  struct Box {
    std::size_t i0, i1, j0, j1;  // cells [i0, i1) x [j0, j1); empty when i0 >= i1
  };
  struct Placed {  // a sub-patch and its first cell in the patch
    Window* window;
    std::size_t i0, j0;
  };
  // The violation of the contact conditions at a cell of gap g: |g| if it carries
  // load, else the overlap -g (negative where the surfaces are apart).
  static double cell_violation(bool loaded, double g) { return loaded ? std::fabs(g) : -g; }
  void add_column(std::size_t k, double c);
  bool predict(std::span<const double> rigid_gap_m, double converged);  // improves the warm start before the iterations
  SolveReport iterate(std::span<const double> rigid_gap_m, const SolveOptions& options, double interference);
  bool solve_in_window(std::span<const double> rigid_gap_m, const SolveOptions& options, double interference,
                       SolveReport& report);
  Placed window_around(const Box& box);  // window nullptr: not worth it

  std::size_t nx_, ny_;
  double dx_, dy_, e_star_, self_compliance_ = 0;
  int threads_;  // for the sub-patches' transforms
  bool is_window_ = false;  // a sub-patch: iterates on itself only
  std::unique_ptr<Fft> fft_;
  std::vector<std::unique_ptr<Window>> windows_;  // most recently used first
  std::vector<double> quadrant_;    // coefficients for offsets (di, dj) >= 0, at dj * nx + di (m/Pa)
  std::vector<double> kernel_hat_;  // their padded spectrum, normalised
  std::vector<float> kernel_hat_f_;  // the same in single precision
  std::vector<float> inverse_hat_;  // the preconditioner's spectrum
  std::vector<double> p_, u_, g_, t_, r_, z_;
  std::vector<double> free_;  // 1 where the pressure may move, else 0
  std::vector<std::uint32_t> cut_;
  std::vector<double> cut_value_;
};

}  // namespace hdisim::ic
