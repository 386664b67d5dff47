// The time stepper on the suspension alone (air bearing off): natural frequencies
// and damping against the closed forms, energy conservation without damping,
// Newmark's second-order convergence, and the seed's one-DOF forced-response
// estimate (section 4.2) reproduced by the x degree of freedom.
#include <gtest/gtest.h>

#include <cmath>

#include "dynamics_test_support.hpp"
#include "hdisim/dynamics/slider_forces.hpp"
#include "hdisim/dynamics/time_stepper.hpp"

namespace hdisim {
namespace {

// A flat slider with the mass centre at the load point's height (so that the load
// point's in-plane springs do not couple x and y to pitch and roll) unless `coupled`.
std::string config(double kz, double cz, double kx, double mass, double dt, bool coupled = false,
                   const std::string& integrator = "spectral_radius = 1.0") {
  char buf[2048];
  std::snprintf(buf, sizeof buf, R"(
[slider]
mass_kg = %.17g
%s
[grid]
nx = 17
ny = 17
refine_features = false
[suspension]
model = "linear"
preload_N = 0.0
stiffness_z_N_m = %.17g
damping_z_N_s_m = %.17g
stiffness_x_N_m = %.17g
stiffness_y_N_m = %.17g
pitch_stiffness_N_m_rad = 1e-4
roll_stiffness_N_m_rad = 1e-4
yaw_stiffness_N_m_rad = 1e-4
[dynamics]
air_bearing = false
start = "attitude"
dt_s = %.17g
t_end_s = 1e-2
%s
[attitude]
fh_m = 100e-9
pitch_rad = 0.0
roll_rad = 0.0
)",
                mass, coupled ? "" : "mass_centre_m = [0.425e-3, 0.0, 0.23e-3]", kz, cz, kx, kx, dt,
                (integrator.find("force_tolerance") == std::string::npos
                     ? integrator + "\nforce_tolerance = 1e-12   # exact coupling: these tests measure the integrator itself"
                     : integrator)
                    .c_str());
  return buf;
}

struct Bench {
  test::TestCase tc;
  Vec6 reference;
  SliderForces forces;
  TimeStepper stepper;
  Bench(const std::string& toml, const Vec6& q0, const Vec6& v0, const Vec6& ref)
      : tc(toml), reference(ref), forces(tc.c, tc.dynamics, reference), stepper(forces, tc.dynamics, [&] {
          StepperState s;
          s.q = q0;
          s.v = v0;
          return s;
        }()) {
    forces.settle(0.0, q0);
    stepper.initialise();
  }
};

Vec6 at_rest() { return {100e-9, 0, 0, 0, 0, 0}; }

TEST(SuspensionAlone, VerticalFrequencyAndDampingMatchTheClosedForm) {
  // m = 1 mg, k = 1e3 N/m: f = sqrt(k/m)/2pi = 5.033 kHz; c for zeta = 0.05.
  const double m = 1e-6, k = 1e3, zeta = 0.05, c = 2 * zeta * std::sqrt(k * m);
  const double dt = 1e-6;
  Vec6 q0 = at_rest();
  q0[0] += 1e-9;
  Bench r(config(k, c, 1e3, m, dt), q0, {}, at_rest());
  // Upward zero crossings of z - z_ref and the peaks: period and logarithmic decrement.
  std::vector<double> crossings, peaks;
  double prev = q0[0] - at_rest()[0], prev2 = prev;
  for (int n = 0; n < 4000; ++n) {
    ASSERT_TRUE(r.stepper.advance());
    const double z = r.stepper.state().q[0] - at_rest()[0], t = r.stepper.state().t_s;
    if (prev < 0 && z >= 0) crossings.push_back(t - dt * z / (z - prev));
    if (prev > prev2 && prev > z && prev > 0) peaks.push_back(prev);
    prev2 = prev;
    prev = z;
  }
  ASSERT_GE(crossings.size(), 10u);
  const double period = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  const double fd = std::sqrt(k / m) * std::sqrt(1 - zeta * zeta) / (2 * M_PI);
  EXPECT_NEAR(1.0 / period / fd, 1.0, 2e-3);  // Newmark's period error (w dt)^2/12 ~ 8e-5 here
  ASSERT_GE(peaks.size(), 6u);
  const double delta = std::log(peaks[0] / peaks[5]) / 5.0;
  const double zeta_measured = delta / std::sqrt(4 * M_PI * M_PI + delta * delta);
  EXPECT_NEAR(zeta_measured / zeta, 1.0, 1e-2);
}

TEST(SuspensionAlone, EnergyIsConservedWithoutDamping) {
  // Generalized-alpha with rho_inf = 1 (average acceleration) conserves the energy of a
  // linear undamped system: over 200 periods it stays within 1e-9 of its initial value.
  const double m = 1e-6, k = 1e3, dt = 2e-6;
  Vec6 q0 = at_rest();
  q0[0] += 1e-9;
  Vec6 v0{};
  v0[3] = 1e-4;  // and an in-plane velocity: x carries energy too
  Bench r(config(k, 0.0, 500.0, m, dt), q0, v0, at_rest());
  auto energy = [&] {
    const auto& s = r.stepper.state();
    const double z = s.q[0] - at_rest()[0], x = s.q[3];
    return 0.5 * m * (s.v[0] * s.v[0] + s.v[3] * s.v[3]) + 0.5 * k * z * z + 0.5 * 500.0 * x * x;
  };
  const double e0 = energy();
  double worst = 0;
  for (int n = 0; n < 40000; ++n) {
    ASSERT_TRUE(r.stepper.advance());
    worst = std::max(worst, std::abs(energy() / e0 - 1));
  }
  EXPECT_LT(worst, 1e-9);
}

// Second order in the step: average-acceleration Newmark, and generalized-alpha
// with numerical damping (rho_inf = 0.6): the error falls 4 times per halving.
void expect_second_order(const std::string& integrator) {
  const double m = 1e-6, k = 1e3, w = std::sqrt(k / m), T = 1e-3;
  auto error = [&](double dt) {
    Vec6 q0 = at_rest();
    q0[0] += 1e-9;
    Bench r(config(k, 0.0, 1e3, m, dt, false, integrator), q0, {}, at_rest());
    const long n = std::lround(T / dt);
    for (long i = 0; i < n; ++i) EXPECT_TRUE(r.stepper.advance());
    return std::abs(r.stepper.state().q[0] - at_rest()[0] - 1e-9 * std::cos(w * T));
  };
  const double e1 = error(1e-6), e2 = error(5e-7), e3 = error(2.5e-7);
  std::printf("%s: errors %.3e %.3e %.3e m, orders %.3f %.3f\n", integrator.c_str(), e1, e2, e3, std::log2(e1 / e2),
              std::log2(e2 / e3));
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.05);
  EXPECT_NEAR(std::log2(e2 / e3), 2.0, 0.05);
}

TEST(SuspensionAlone, NewmarkConvergesAtSecondOrderInTheStep) {
  expect_second_order("integrator = \"newmark\"\nnewmark_beta = 0.25\nnewmark_gamma = 0.5");
}

TEST(SuspensionAlone, GeneralizedAlphaConvergesAtSecondOrderInTheStep) {
  expect_second_order("spectral_radius = 0.6");
}

// The system shall damp, with generalized-alpha, a mode the step does not resolve
// (omega dt = 1e3) by the spectral radius rho_inf per step (Chung & Hulbert 1993: all
// three roots of the amplification matrix tend to -rho_inf there, measured between
// steps 100 and 300), and keep one it resolves (omega dt = 0.05) to O((omega dt)^3)
// per cycle.
TEST(SuspensionAlone, GeneralizedAlphaDampsOnlyTheUnresolvedFrequencies) {
  const double m = 1e-6, rho = 0.6;
  // Amplitude (energy norm) after each of `marks` steps.
  auto amplitudes = [&](double k, double dt, std::vector<int> marks) {
    Vec6 q0 = at_rest();
    q0[0] += 1e-9;
    // The stiff spring's forces are ~1e5 N: a coupling tolerance their rounding can meet.
    Bench r(config(k, 0.0, 1e3, m, dt, false, "spectral_radius = 0.6\nforce_tolerance = 0.1"), q0, {}, at_rest());
    std::vector<double> out;
    int done = 0;
    for (int mark : marks) {
      for (; done < mark; ++done) EXPECT_TRUE(r.stepper.advance()) << r.stepper.failure();
      const auto& s = r.stepper.state();
      const double w = std::sqrt(k / m), z = s.q[0] - at_rest()[0];
      out.push_back(std::hypot(z, s.v[0] / w));
    }
    return out;
  };
  const double w_hi = 1e3 / 1e-7;
  const auto a = amplitudes(m * w_hi * w_hi, 1e-7, {100, 300});
  const double per_step = std::pow(a[1] / a[0], 1.0 / 200);
  std::printf("rho_inf %.2f: amplitude per step at omega dt 1e3: %.4f\n", rho, per_step);
  EXPECT_NEAR(per_step, rho, 0.005);
  const double w_lo = 0.05 / 1e-7;
  const auto b = amplitudes(m * w_lo * w_lo, 1e-7, {1257});  // 10 periods
  const double per_cycle = std::pow(b[0] / 1e-9, 0.1);
  std::printf("  amplitude per cycle at omega dt 0.05: %.7f\n", per_cycle);
  EXPECT_GT(per_cycle, 1 - 1e-4);
  EXPECT_LT(per_cycle, 1.0);
}

TEST(SuspensionAlone, CoupledInPlaneAndPitchModesMatchTheEigenvalues) {
  // Mass centre at mid-thickness, load point on the back: the x spring at the load
  // point couples x and pitch, K = [[kx, kx rz], [kx rz, kp + kx rz^2]] on (x, pitch).
  const double m = 1e-6, kx = 1e3, dt = 2e-7;
  Bench r(config(1e3, 0.0, kx, m, dt, true), [] {
    Vec6 q = at_rest();
    q[3] = 1e-9;
    return q;
  }(), {}, at_rest());
  const SliderBody& b = r.tc.c.body;
  const double rz = 0.23e-3 - b.centre_z_m, kp = 1e-4, Ip = b.inertia_pitch_kg_m2;
  // Generalized eigenvalues of (K, M) in closed form.
  const double a = kx / m, d = (kp + kx * rz * rz) / Ip, off = kx * rz / std::sqrt(m * Ip);
  const double mean = 0.5 * (a + d), disc = std::sqrt(0.25 * (a - d) * (a - d) + off * off);
  const double f_low = std::sqrt(mean - disc) / (2 * M_PI), f_high = std::sqrt(mean + disc) / (2 * M_PI);
  ASSERT_GT(f_high / f_low, 1.5);  // two well-separated modes
  // x(t) is a sum of two cosines; least-squares fit of their amplitudes at the
  // closed-form frequencies leaves a residual at the level of Newmark's phase error.
  std::vector<double> t, x;
  for (int n = 0; n < 3000; ++n) {
    ASSERT_TRUE(r.stepper.advance());
    t.push_back(r.stepper.state().t_s);
    x.push_back(r.stepper.state().q[3]);
  }
  double s11 = 0, s12 = 0, s22 = 0, b1 = 0, b2 = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double c1 = std::cos(2 * M_PI * f_low * t[i]), c2 = std::cos(2 * M_PI * f_high * t[i]);
    s11 += c1 * c1, s12 += c1 * c2, s22 += c2 * c2, b1 += c1 * x[i], b2 += c2 * x[i];
  }
  const double det = s11 * s22 - s12 * s12, A1 = (s22 * b1 - s12 * b2) / det, A2 = (s11 * b2 - s12 * b1) / det;
  double res = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    res = std::max(res, std::abs(x[i] - A1 * std::cos(2 * M_PI * f_low * t[i]) - A2 * std::cos(2 * M_PI * f_high * t[i])));
  EXPECT_NEAR(A1 + A2, 1e-9, 1e-12);  // x(0)
  EXPECT_LT(res, 2e-3 * 1e-9);
}

TEST(SuspensionAlone, OneDofForcedResponseOfTheSeed) {
  // Seed section 4.2: K = 1.316e3 N/m, fn = 8 kHz, f = 400 kHz, zeta = 0,
  // F0 = 0.05 x 0.3 x 9.8 mN = 0.147 mN: amplitude (F0/K)/|1 - f^2/fn^2| = 0.0447 nm.
  const double K = 1.316e3, fn = 8e3, f = 400e3, F0 = 0.05 * 0.3 * 9.8e-3;
  const double m = K / std::pow(2 * M_PI * fn, 2);
  const double X = (F0 / K) / (1 - (f / fn) * (f / fn));  // negative: in antiphase
  const double dt = 1.0 / (f * 200);
  // Start on the particular solution x = X sin(w t): no free vibration at fn.
  Vec6 v0{};
  v0[3] = X * 2 * M_PI * f;
  Bench r(config(1e3, 0.0, K, m, dt), at_rest(), v0, at_rest());
  r.forces.external = [&](double t) {
    Vec6 e{};
    e[3] = F0 * std::sin(2 * M_PI * f * t);
    return e;
  };
  r.stepper.initialise();
  double xmax = 0;
  for (int n = 0; n < 200 * 40; ++n) {
    ASSERT_TRUE(r.stepper.advance());
    xmax = std::max(xmax, std::abs(r.stepper.state().q[3]));
  }
  EXPECT_NEAR(std::abs(X), 0.0447e-9, 0.0005e-9);
  EXPECT_NEAR(xmax / std::abs(X), 1.0, 1e-2);
}

}  // namespace
}  // namespace hdisim
