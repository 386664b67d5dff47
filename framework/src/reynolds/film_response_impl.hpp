// What BearingSolver hands to FilmResponse: the linearised film of one converged
// steady solve, in the solver's unknowns (interior nodes) and non-dimensional pressure.
#pragma once

#include <array>
#include <complex>
#include <memory>
#include <vector>

#include "big_vector.hpp"
#include "complex_direct.hpp"
#include "hdisim/reynolds/film_response.hpp"
#include "parallel.hpp"
#include "stencil.hpp"

namespace hdisim {

struct FilmResponse::Impl {
  FilmResponseOptions opt;
  std::size_t n = 0;                           // unknowns
  std::vector<std::size_t> node;               // grid node of each unknown
  std::size_t grid_nodes = 0;                  // nx * ny
  reynolds::Stencil5 J;                        // steady Jacobian dR/dP
  std::vector<double> D;                       // sigma A H per unknown (s)
  std::array<std::vector<double>, 3> Ra, G;    // dR/da and sigma A P dH/da per unit attitude
  std::array<std::vector<double>, 6> rows;     // loads per unit P (N, N m), BearingLoads order
  Eigen::Matrix<double, 6, 3> Fa = Eigen::Matrix<double, 6, 3>::Zero();  // loads per unit attitude at fixed P
  std::unique_ptr<reynolds::ComplexSymbolic> symbolic;

  // An expansion point of the basis: the exact solution at s and its first Taylor
  // coefficients in s, from one complex LU kept while the model may still grow.
  struct Shift {
    std::complex<double> s;
    std::unique_ptr<reynolds::ComplexFactor> lu;
    std::array<std::vector<std::complex<double>>, 3> last;  // the last coefficient per attitude column
    int moments = 0;
  };
  std::vector<Shift> expansion;

  // The orthonormal basis: the first r columns (n doubles each) of one allocation on
  // huge pages, sized at the start for what the shift and moment budget usually adds,
  // so that it is seldom copied; pages are touched only as columns are written. J V is
  // not kept: J^T applied to the new columns gives the projections (less memory and
  // fewer page faults, which cost more than the products in a virtual machine).
  class Basis {
   public:
    Basis() = default;
    Basis(const Basis&) = delete;
    Basis& operator=(const Basis&) = delete;
    ~Basis();
    // Room for `cols` columns of `rows` doubles, keeping the first `used`.
    void reserve(Eigen::Index rows, Eigen::Index cols, Eigen::Index used);
    Eigen::Map<Eigen::MatrixXd> cols(Eigen::Index first, Eigen::Index count) { return {p_ + first * rows_, rows_, count}; }
    Eigen::Map<const Eigen::MatrixXd> cols(Eigen::Index first, Eigen::Index count) const {
      return {p_ + first * rows_, rows_, count};
    }
    Eigen::Index capacity() const { return cap_; }

   private:
    double* p_ = nullptr;
    Eigen::Index rows_ = 0, cap_ = 0;
  };
  Basis basis;
  Eigen::Index r = 0;
  auto V() const { return basis.cols(0, r); }
  Eigen::MatrixXd RaG;  // n x 12: Ra and G per attitude, then the load rows (for the projections)
  // The reduced operator in Schur form, so that each s costs a triangular solve
  // (O(r^2)) instead of an LU (O(r^3)), stably: with Dr = L L^T and
  // L^-1 Jr L^-T = U R U^H (U unitary, R upper triangular),
  //   x(s) = -X (R + s I)^-1 (PB + s PG),  X = L^-T U,  PB = U^H L^-1 Br,  PG = U^H L^-1 Gr,
  // and the loads CX = Cr X.
  Eigen::MatrixXcd R, X, PB, PG, CX;
  StateSpace ss;
  std::vector<std::complex<double>> shifts;
  double wall_s = 0;

  // Factorises at each s (side by side) and adds the solutions and their first
  // derivatives to the basis.
  void add_shifts(const std::vector<std::complex<double>>& s);
  // `more` further Taylor coefficients at the expansion points `which` (solves with
  // their kept LUs, side by side).
  void add_moments(const std::vector<std::size_t>& which, int more);
  // Orthonormalises `vectors` into V and projects the operator again.
  void extend(std::vector<Eigen::VectorXd> vectors);
  std::unique_ptr<reynolds::Team> team;  // for the products over the basis (never null once built)
  // A^T B, C -= A M and W -= Q Q^T W over the n rows, on the team.
  Eigen::MatrixXd inner(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::MatrixXd>& B) const;
  void subtract_product(Eigen::Ref<Eigen::MatrixXd> C, const Eigen::Ref<const Eigen::MatrixXd>& A,
                        const Eigen::Ref<const Eigen::MatrixXd>& M) const;
  void project_out(Eigen::Ref<Eigen::MatrixXd> W, const Eigen::Ref<const Eigen::MatrixXd>& Q) const;
  // The reduced matrices' rows and columns for basis columns r0 onwards.
  void project(Eigen::Index r0);
  // The expansion point that can take more coefficients nearest s in log |s|, or -1.
  long nearest(std::complex<double> s) const;
  // The initial shifts over the band, then more coefficients (or shifts) where the
  // midpoints (in log f) between neighbouring shifts have a residual above the
  // tolerance.
  void build();
  // Makes the residual at s at most the tolerance if the budget allows: more
  // coefficients at the nearest shift, else a shift at s. True when anything was added.
  bool refine(std::complex<double> s);
  // Reduced solution at s: r x 3.
  Eigen::MatrixXcd reduced(std::complex<double> s) const;
  double residual(std::complex<double> s) const;
  FilmLoads loads_of(const Eigen::MatrixXcd& P_full) const;  // n x 3 full solution
  FilmLoads reduced_loads(std::complex<double> s) const;
  void make_schur_form();
  Eigen::MatrixXcd triangular(std::complex<double> s) const;  // (R + sI)^-1 (PB + s PG), r x 3
};

}  // namespace hdisim
