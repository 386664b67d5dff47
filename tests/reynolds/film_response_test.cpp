// The film's linear response (film_response.hpp): the reduced model against full
// complex solves, its low- and high-frequency limits against the static sensitivity
// and the trapped gas, and the incompressible squeeze film of parallel plates against
// the closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "hdisim/reynolds/bearing.hpp"
#include "test_models.hpp"

namespace hdisim {
namespace {

using namespace hdisim::test;
using cd = std::complex<double>;

cd at_Hz(double f) { return cd(0.0, 2 * M_PI * f); }

double relative_error(const FilmLoads& a, const FilmLoads& b) { return (a - b).norm() / b.norm(); }

// The system shall damp the squeeze film of parallel plates at rest as the
// incompressible closed form does at low frequency: C = mu B L^3 / h^3 times the
// finite-width factor 1 - (192 L / (pi^5 B)) sum_{n odd} tanh(n pi B / 2L) / n^5
// (Hamrock, Schmid & Jacobson, Fundamentals of Fluid Film Lubrication, 2004, ch. 10),
// with no stiffness (the gas has time to flow out).
TEST(FilmResponse, ParallelPlatesDampLikeTheIncompressibleSqueezeFilm) {
  const double L = 1e-3, B = 4e-3, h0 = 10e-6;
  const AirProperties air = standard_air();
  const Grid g = make_grid(uniform_line(0, L, 101), uniform_line(-B / 2, B / 2, 161));
  const FlatRecess flat(L, B);
  const Continuum slip;
  ReynoldsOptions o;
  o.tolerance = 1e-12;
  BearingSolver s(g, flat, air, DiskMotion{20e-3, 0.0, 0.0}, slip, o);  // disk at rest
  s.solve({h0, 0, 0});
  // sigma = 12 mu w L^2 / (p_a h^2) = 2.6e-3 at 1 Hz: incompressible far up the band.
  FilmResponseOptions fo;
  fo.f_min_Hz = 0.1;
  fo.f_max_Hz = 1e3;
  const FilmResponse r = s.film_response(fo);
  double series = 0;
  for (int n = 1; n < 200; n += 2) series += std::tanh(n * M_PI * B / (2 * L)) / std::pow(n, 5);
  const double C_exact = air.viscosity_Pa_s * B * L * L * L / (h0 * h0 * h0) * (1 - 192 * L / (std::pow(M_PI, 5) * B) * series);
  const double f = 1.0, w = 2 * M_PI * f;
  const cd dF = r.loads(at_Hz(f))(0, 0);  // d(load)/d(fh): -K - i w C
  std::printf("squeeze plates: C %.6e N s/m, closed form %.6e (%.2e); K %.3e N/m; basis %d, %zu shifts\n",
              -dF.imag() / w, C_exact, -dF.imag() / w / C_exact - 1, -dF.real(), r.basis_size(), r.shifts().size());
  EXPECT_NEAR(-dF.imag() / w / C_exact, 1.0, 5e-3);
  // The compressibility's stiffness is second order in sigma: ~ sigma C w.
  EXPECT_LT(std::fabs(dF.real()), 1e-2 * std::fabs(dF.imag()));
}

struct PlaneSlider {
  FlatRecess flat{0.85e-3, 0.70e-3};
  FukuiKanekoFit slip;
  Grid g = Grid::uniform(0.85e-3, 0.70e-3, 65, 65);
  BearingSolver s{g, flat, standard_air(), uniform_flow(24.0), slip, ReynoldsOptions{}};
  Attitude a{20e-9, 100e-6, 1e-6};
  BearingSolution steady = s.solve(a);
};

// The system shall give, from the reduced model, the full solution's loads at any
// frequency of the band (not only at its shifts), and tend to the static sensitivity
// at low frequency and to the isothermal trapped gas, -sum p/h dA, at high frequency.
TEST(FilmResponse, PlaneSliderReducedModelLimitsAndAccuracy) {
  PlaneSlider c;
  const LoadSensitivity S = c.s.load_sensitivity();
  FilmResponseOptions fo;
  fo.f_min_Hz = 10;
  fo.f_max_Hz = 1e7;
  const FilmResponse r = c.s.film_response(fo);
  std::printf("plane slider: basis %d, %zu shifts, %.2f s\n", r.basis_size(), r.shifts().size(), r.build_wall_s());
  for (double f : {37.0, 3.3e3, 5.1e4, 2.7e5, 8.8e5, 4.3e6}) {
    const double e = relative_error(r.loads(at_Hz(f)), r.exact_loads(at_Hz(f)));
    std::printf("  f %.3g Hz: reduced vs full %.2e, residual %.2e\n", f, e, r.residual(at_Hz(f)));
    EXPECT_LT(e, 1e-5) << f;
  }
  // The static sensitivity is solved to 1e-6 (load_sensitivity): agreement to 1e-5.
  const FilmLoads low = r.loads(at_Hz(10.0));
  for (int row = 0; row < 3; ++row) {
    double scale = 0;
    for (int col = 0; col < 3; ++col) scale = std::max(scale, std::fabs(S[row][col]));
    for (int col = 0; col < 3; ++col) EXPECT_NEAR(low(row, col).real(), S[row][col], 1e-5 * scale) << row << col;
  }
  // Trapped gas: the interior nodes' p/h (the boundary holds p_a); at 1 GHz the
  // escape layer is below every cell.
  double K_inf = 0;
  for (std::size_t j = 1; j + 1 < c.g.ny(); ++j)
    for (std::size_t i = 1; i + 1 < c.g.nx(); ++i) {
      const std::size_t k = c.g.index(i, j);
      K_inf += c.steady.pressure_Pa[k] / c.steady.spacing_m[k] * c.g.area_m2[k];
    }
  const cd high = r.exact_loads(at_Hz(1e9))(0, 0);
  std::printf("  1 GHz: -dF/dfh %.6e N/m, trapped gas %.6e N/m\n", -high.real(), K_inf);
  EXPECT_NEAR(-high.real() / K_inf, 1.0, 2e-3);
  EXPECT_LT(std::fabs(high.imag()), 1e-2 * K_inf);
}

// The system shall hold the reduced model to its tolerance over a stepped ABS (the
// femto-like rails and pads), and refine it where asked at a damped complex s.
TEST(FilmResponse, SteppedAbsReducedModelMatchesFullSolves) {
  const FemtoLike abs;
  const FukuiKanekoFit slip;
  const Grid g = femto_grid(65);
  BearingSolver s(g, abs, standard_air(), cml_femto_disk(), slip, ReynoldsOptions{});
  s.solve({10e-9, 50e-6, 0});
  FilmResponse r = s.film_response({});
  for (double f : {2.1e3, 6.4e4, 4.1e5, 1.9e6}) {
    const double e = relative_error(r.loads(at_Hz(f)), r.exact_loads(at_Hz(f)));
    EXPECT_LT(e, 1e-5) << f;
  }
  const cd s_damped(-3e5, 2 * M_PI * 3e5);
  const int before = r.basis_size();
  r.add_shift(s_damped);
  EXPECT_GT(r.basis_size(), before);
  EXPECT_LT(relative_error(r.loads(s_damped), r.exact_loads(s_damped)), 1e-9);
  // Later solves do not touch a response already built.
  const FilmLoads kept = r.loads(at_Hz(1e5));
  s.solve({12e-9, 50e-6, 0});
  EXPECT_EQ((r.loads(at_Hz(1e5)) - kept).norm(), 0.0);
}

TEST(FilmResponse, NeedsAConvergedSteadySolve) {
  const FemtoLike abs;
  const FukuiKanekoFit slip;
  BearingSolver s(femto_grid(33), abs, standard_air(), cml_femto_disk(), slip, ReynoldsOptions{});
  EXPECT_THROW(s.film_response({}), std::logic_error);
  const BearingSolution st = s.solve({10e-9, 50e-6, 0});
  const Transient tr{1e-7, st.ph_Pa_m};
  s.solve({10e-9, 50e-6, 0}, st.pressure_Pa, {}, &tr);
  EXPECT_THROW(s.film_response({}), std::logic_error);
}

}  // namespace
}  // namespace hdisim
