// Air-bearing cost of a dynamic time step, emulated as the six-DOF solver calls it
// (BM_TimeStep*), and the whole step of the six-DOF stepper (BM_Stepper*, below):
// per step of dt = 1e-7 s, one solve at the Newmark predictor's attitude warm-started
// from the previous step's pressure, then force-convergence solves at corrected
// attitudes (each warm-started from the last solve), all with the squeeze term of the
// step (Transient{dt, previous step's p h}, to [dynamics] film_tolerance). The slider
// oscillates about its steady attitude at 100 kHz with 0.1 nm amplitude in spacing,
// pitch (0.1 nm over the length) and roll (0.1 nm over the half width), out of phase.
//
// Cases: the micro-trailing-pad slider (configs/femto_mtp.toml, FK / Wu-Bogy slip)
// and the CML femto sample (HDISIM_CML_SAMPLE_DIR, Fukui-Kaneko), on nx = ny grids.
// Each benchmark iteration is `kStepsPerIteration` consecutive steps of one flight.
//
//   build/bin/timestep_bench --benchmark_repetitions=5 --benchmark_filter='Mtp/257/1/3/0'
//
// Counters: ms per step and per solve, Newton and FGMRES iterations per solve, and the
// split of a step into residual/Jacobian evaluation, linear set-up, linear solve,
// outputs and the rest (all in ms per step). `min` aggregates are reported because
// the machine is shared: the minimum is the least disturbed repetition.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cml_femto_case.hpp"
#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/dynamics/dynamics_options.hpp"
#include "hdisim/dynamics/slider_forces.hpp"
#include "hdisim/dynamics/time_stepper.hpp"
#include "hdisim/steady/steady_solver.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace {

using namespace hdisim;

constexpr double kDt = 1e-7;            // s
constexpr double kFrequency = 100e3;    // Hz
constexpr double kAmplitude = 0.1e-9;   // m
constexpr int kStepsPerIteration = 20;

std::string cml_config(int n) {
  return hdisim::bench::cml_femto_config(n, "refine_x_m = [0.000785, 0.0008435]\nrefine_x_factor = [6.0]\n"
                                            "refine_y_m = [-5e-05, 5e-05]\nrefine_y_factor = [5.0]\n");
}

struct Flight {
  SliderCase c;
  Attitude steady;
  double length_m = 0, half_width_m = 0;
  std::vector<double> p, ph;  // state at the end of the last step
  std::vector<double> p_prev, guess;  // the step before, for the extrapolated start
  BearingSolution sol;
  long step = 0;

  Attitude at(long n) const {
    const double w = 2 * M_PI * kFrequency * kDt * double(n);
    return {steady.fh_m + kAmplitude * std::sin(w), steady.pitch_rad + kAmplitude / length_m * std::sin(w + 1.0),
            steady.roll_rad + kAmplitude / half_width_m * std::sin(w + 2.0)};
  }
};

std::unique_ptr<Flight> make_flight(const std::string& which, int n, int threads) {
  static PluginRegistry registry = [] {
    PluginRegistry r = PluginRegistry::with_defaults();
    r.scan(HDISIM_PLUGIN_DIR);
    return r;
  }();
  const std::vector<std::string> overrides{"grid.nx=" + std::to_string(n), "grid.ny=" + std::to_string(n),
                                           "solver.threads=" + std::to_string(threads)};
  const RunConfig config =
      which.starts_with("mtp") ? load_config(run_schema(), std::filesystem::path(HDISIM_SOURCE_DIR) / "configs" / "femto_mtp.toml", overrides,
                                   registry)
                     : load_config_text(run_schema(), cml_config(n), "cml_femto_bench.toml", overrides, registry);
  auto f = std::make_unique<Flight>();
  f->c = make_case(config, registry);
  // The flight starts from the steady flying attitude (not timed).
  const SteadyResult st = solve_steady(*f->c.solver, *f->c.suspension.object, f->c.attitude, {});
  f->steady = st.attitude;
  const Grid& g = f->c.grid();
  f->length_m = g.x_m.back();
  f->half_width_m = 0.5 * (g.y_m.back() - g.y_m.front());
  f->p = st.bearing.pressure_Pa;
  f->ph = st.bearing.ph_Pa_m;
  f->guess = f->p;
  return f;
}

Flight& flight(const std::string& which, int n, int threads) {
  static std::map<std::string, std::unique_ptr<Flight>> cache;
  const std::string key = which + std::to_string(n) + "/" + std::to_string(threads);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, make_flight(which, n, threads)).first;
  return *it->second;
}

struct Tally {
  double wall_s = 0, cpu_s = 0;
  long solves = 0, newton = 0, linear = 0, fallbacks = 0, steps = 0;
  SolveTiming split;
};

double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// `count` consecutive steps of the flight (kept out of line so that a profiler can
// collect this function alone: valgrind --tool=callgrind --collect-atstart=no
// --toggle-collect='*take_steps*').
// `solves`: per step, the predictor's solve and solves-1 force-convergence
// corrections. `extrapolate`: the first solve of a step starts from the pressure
// extrapolated linearly from the last two steps instead of the last step's.
[[gnu::noinline]] void take_steps(Flight& f, int count, int solves, bool extrapolate, Tally& t) {
  BearingSolver& solver = *f.c.solver;
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_now();
  for (int s = 0; s < count; ++s) {
    const long k = ++f.step;
    const Attitude now = f.at(k - 1), prev = f.at(k - 2), truth = f.at(k);
    // Constant-velocity predictor; each correction removes 90% of what is left.
    const Attitude pred{2 * now.fh_m - prev.fh_m, 2 * now.pitch_rad - prev.pitch_rad,
                        2 * now.roll_rad - prev.roll_rad};
    const Transient tr{kDt, f.ph, DynamicsOptions{}.film_tolerance};  // as the stepper solves
    if (extrapolate) {
      if (f.p_prev.empty()) f.p_prev = f.p;
      for (std::size_t k = 0; k < f.p.size(); ++k) f.guess[k] = std::max(2 * f.p[k] - f.p_prev[k], 0.5 * f.p[k]);
    }
    double left = solves > 1 ? 1.0 : 0.0;
    for (int q = 0; q < solves; ++q, left *= 0.1) {
      const Attitude a{truth.fh_m + left * (pred.fh_m - truth.fh_m),
                       truth.pitch_rad + left * (pred.pitch_rad - truth.pitch_rad),
                       truth.roll_rad + left * (pred.roll_rad - truth.roll_rad)};
      const std::span<const double> start = q > 0 ? std::span<const double>(f.sol.pressure_Pa)
                                            : extrapolate ? std::span<const double>(f.guess)
                                                          : std::span<const double>(f.p);
      solver.solve_into(f.sol, a, start, {}, &tr);
      ++t.solves;
      if (std::getenv("HDISIM_BENCH_HISTORY")) {
        std::fprintf(stderr, "step %ld solve %d: newton %d fgmres %d |", k, q, f.sol.iterations,
                     f.sol.linear_iterations);
        for (double r : f.sol.residual_history) std::fprintf(stderr, " %.2e", r);
        std::fprintf(stderr, "\n");
      }
      t.newton += f.sol.iterations;
      t.linear += f.sol.linear_iterations;
      t.fallbacks += f.sol.linear_fallbacks;
      t.split.evaluate_s += f.sol.timing.evaluate_s;
      t.split.linear_setup_s += f.sol.timing.linear_setup_s;
      t.split.linear_solve_s += f.sol.timing.linear_solve_s;
      t.split.outputs_s += f.sol.timing.outputs_s;
    }
    if (extrapolate) std::copy(f.p.begin(), f.p.end(), f.p_prev.begin());
    std::copy(f.sol.pressure_Pa.begin(), f.sol.pressure_Pa.end(), f.p.begin());
    std::copy(f.sol.ph_Pa_m.begin(), f.sol.ph_Pa_m.end(), f.ph.begin());
    ++t.steps;
  }
  t.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.cpu_s += cpu_now() - c0;
}

void run(benchmark::State& state, const std::string& which) {
  const int n = int(state.range(0)), threads = int(state.range(1)), solves = int(state.range(2));
  const bool extrapolate = state.range(3) != 0;
  // One flight per grid, thread count and start: a run continues where the last stopped.
  Flight& f = flight(which + (extrapolate ? "x" : ""), n, threads);
  Tally t;
  for (auto _ : state) take_steps(f, kStepsPerIteration, solves, extrapolate, t);
  const double per_step = 1e3 / double(t.steps);
  state.counters["ms_per_step"] = t.wall_s * per_step;
  state.counters["cpu_ms_per_step"] = t.cpu_s * per_step;
  state.counters["ms_per_solve"] = 1e3 * t.wall_s / double(t.solves);
  state.counters["newton_per_solve"] = double(t.newton) / double(t.solves);
  state.counters["fgmres_per_solve"] = double(t.linear) / double(t.solves);
  state.counters["lu_fallbacks"] = double(t.fallbacks);
  state.counters["eval_ms"] = t.split.evaluate_s * per_step;
  state.counters["setup_ms"] = t.split.linear_setup_s * per_step;
  state.counters["krylov_ms"] = t.split.linear_solve_s * per_step;
  state.counters["outputs_ms"] = t.split.outputs_s * per_step;
  state.counters["rest_ms"] =
      (t.wall_s - t.split.evaluate_s - t.split.linear_setup_s - t.split.linear_solve_s - t.split.outputs_s) * per_step;
  state.counters["load_mN"] = 1e3 * f.sol.loads.load_N;
  state.SetLabel(std::string(which == "mtp" ? "femto_mtp, fk_wu_bogy" : "CML femto, fukui_kaneko") +
                 (extrapolate ? ", extrapolated start" : ""));
}

// The whole step as `hdisim run` takes it (BM_Stepper): the six-DOF Newmark stepper
// with its coupling iteration, the film solves, the suspension, at dt = 1e-7 s, from
// the steady attitude with the in-plane motion at rest (as `hdisim run` starts by
// default: the shear sets the in-plane mode and, through it, the air-bearing modes
// ringing) and optionally released higher (a harder case: 0.5 nm makes the fast modes
// ring 7 times stronger). Arguments: grid, threads, release height in 0.1 nm.
// Counters per nominal step: force evaluations (coupling iterations), Reynolds Newton
// iterations.
struct Stepping {
  SliderCase c;
  DynamicsOptions o;
  std::unique_ptr<SliderForces> forces;
  std::unique_ptr<TimeStepper> stepper;
};

Stepping& stepping(const std::string& which, int n, int threads, int release) {
  static std::map<std::string, std::unique_ptr<Stepping>> cache;
  const std::string key = which + std::to_string(n) + "/" + std::to_string(threads) + "/" + std::to_string(release);
  auto it = cache.find(key);
  if (it != cache.end()) return *it->second;
  PluginRegistry registry = PluginRegistry::with_defaults();
  registry.scan(HDISIM_PLUGIN_DIR);
  const std::vector<std::string> overrides{"grid.nx=" + std::to_string(n), "grid.ny=" + std::to_string(n),
                                           "solver.threads=" + std::to_string(threads), "dynamics.progress=false"};
  const RunConfig config =
      which == "mtp" ? load_config(run_schema(), std::filesystem::path(HDISIM_SOURCE_DIR) / "configs" / "femto_mtp.toml", overrides,
                                   registry)
                     : load_config_text(run_schema(), cml_config(n), "cml_femto_bench.toml", overrides, registry);
  auto r = std::make_unique<Stepping>();
  r->c = make_case(config, registry);
  r->o = DynamicsOptions::from(config.section("dynamics"));
  const SteadyResult st = solve_steady(steady_problem(r->c), r->c.attitude, {});
  if (!st.converged) throw std::runtime_error("steady: " + st.failure);
  const double L = r->c.grid().x_m.back();
  const Vec6 ref{z_of(st.attitude, r->c.body, L), st.attitude.pitch_rad, st.attitude.roll_rad, 0, 0, 0};
  r->forces = std::make_unique<SliderForces>(r->c, r->o, ref);
  StepperState init;
  init.q = ref;
  init.q[0] += 0.1e-9 * release;
  r->forces->settle(0.0, init.q, st.bearing.pressure_Pa);
  r->stepper = std::make_unique<TimeStepper>(*r->forces, r->o, init);
  r->stepper->initialise();
  for (int k = 0; k < 20; ++k) r->stepper->advance();  // past the first steps' matrix builds
  return *cache.emplace(key, std::move(r)).first->second;
}

void run_stepper(benchmark::State& state, const std::string& which) {
  const int n = int(state.range(0)), threads = int(state.range(1)), release = int(state.range(2));
  Stepping* rp = nullptr;
  try {
    rp = &stepping(which, n, threads, release);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  Stepping& r = *rp;
  const long c0 = r.stepper->state().coupling_iterations, n0 = r.stepper->state().reynolds_iterations;
  long steps = 0;
  double wall = 0, cpu = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double k0 = cpu_now();
    for (int k = 0; k < kStepsPerIteration; ++k)
      if (!r.stepper->advance()) state.SkipWithError(r.stepper->failure().c_str());
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += cpu_now() - k0;
    steps += kStepsPerIteration;
  }
  state.counters["ms_per_step"] = 1e3 * wall / double(steps);
  state.counters["cpu_ms_per_step"] = 1e3 * cpu / double(steps);
  state.counters["evaluations_per_step"] = double(r.stepper->state().coupling_iterations - c0) / double(steps);
  state.counters["newton_per_step"] = double(r.stepper->state().reynolds_iterations - n0) / double(steps);
  state.SetLabel(which == "mtp" ? "femto_mtp (in contact)" : "CML femto, fukui_kaneko");
}

void BM_StepperCmlFemto(benchmark::State& s) {
  if (!std::filesystem::exists(std::string(HDISIM_CML_SAMPLE_DIR) + "/Rail.dat")) {
    s.SkipWithError("CML femto sample not found at HDISIM_CML_SAMPLE_DIR (tools/fetch_cml_sample.sh)");
    return;
  }
  run_stepper(s, "cml");
}
void BM_StepperMtp(benchmark::State& s) { run_stepper(s, "mtp"); }

void BM_TimeStepMtp(benchmark::State& s) { run(s, "mtp"); }
void BM_TimeStepCmlFemto(benchmark::State& s) {
  if (!std::filesystem::exists(std::string(HDISIM_CML_SAMPLE_DIR) + "/Rail.dat")) {
    s.SkipWithError("CML femto sample not found at HDISIM_CML_SAMPLE_DIR (tools/fetch_cml_sample.sh)");
    return;
  }
  run(s, "cml");
}

double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

}  // namespace

// Args: grid nodes per side, threads, solves per step, extrapolated start (0/1).
BENCHMARK(BM_TimeStepMtp)
    ->ArgsProduct({{129, 257, 513}, {1, 2}, {1, 3}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1)
    ->ComputeStatistics("min", min_of);
BENCHMARK(BM_TimeStepCmlFemto)
    ->ArgsProduct({{129, 257, 513}, {1, 2}, {1, 3}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1)
    ->ComputeStatistics("min", min_of);
// Args: grid nodes per side, threads, release height above steady (0.1 nm).
BENCHMARK(BM_StepperCmlFemto)
    ->ArgsProduct({{129, 257}, {1, 2}, {0, 5}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1)
    ->ComputeStatistics("min", min_of);
BENCHMARK(BM_StepperMtp)
    ->ArgsProduct({{129, 257}, {1, 2}, {0, 5}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1)
    ->ComputeStatistics("min", min_of);

BENCHMARK_MAIN();
