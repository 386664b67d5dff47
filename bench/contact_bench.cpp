// Elastic contact cost (influence_coefficient's solver): one DC-FFT deflection, a
// Hertz solve from zero pressure, and a warm-started re-solve after a 1 % change of
// approach, on n x n contact grids (sphere R = 1 mm, 10 nm approach, contact radius
// 0.3 of the patch width; default tolerance); and the plugin on the femto slider's
// trailing pad through the framework's SurfaceForces. docs/performance.md, "Contact".
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/sections/run_schema.hpp"
#include "ic_contact/elastic_patch.hpp"

namespace {

using hdisim::ic::ElasticPatch;

constexpr double kR = 1e-3, kDelta = 10e-9, kEStar = 7.296e10;

// FFTW planning from $HDISIM_FFT_PLANNING (`estimate`, the plugin's default, or
// `measure`).
hdisim::ic::FftPlanning planning() {
  const char* p = std::getenv("HDISIM_FFT_PLANNING");
  return p && std::string(p) == "measure" ? hdisim::ic::FftPlanning::measure : hdisim::ic::FftPlanning::estimate;
}

// FFT threads from $HDISIM_FFT_THREADS (default 1).
int threads() {
  const char* t = std::getenv("HDISIM_FFT_THREADS");
  return t ? std::max(1, std::atoi(t)) : 1;
}

struct Case {
  std::size_t n;
  double d;
  std::vector<double> gap;  // sphere at zero approach
  Case(std::size_t n_) : n(n_), d(3.2 * std::sqrt(kR * kDelta) / double(n_)), gap(n_ * n_) {
    const double c = 0.5 * double(n) * d;
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < n; ++i) {
        const double x = (double(i) + 0.5) * d - c, y = (double(j) + 0.5) * d - c;
        gap[j * n + i] = (x * x + y * y) / (2 * kR);
      }
  }
  std::vector<double> at(double delta) const {
    std::vector<double> g(gap);
    for (double& v : g) v -= delta;
    return g;
  }
};

void BM_Deflect(benchmark::State& state) {
  const Case c(std::size_t(state.range(0)));
  ElasticPatch e(c.n, c.n, c.d, c.d, kEStar, planning(), threads());
  std::vector<double> p(c.n * c.n, 1e6), u(c.n * c.n);
  for (auto _ : state) {
    e.deflect(p, u);
    benchmark::DoNotOptimize(u.data());
  }
}
BENCHMARK(BM_Deflect)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);

void BM_HertzCold(benchmark::State& state) {
  const Case c(std::size_t(state.range(0)));
  ElasticPatch e(c.n, c.n, c.d, c.d, kEStar, planning(), threads());
  const auto g = c.at(kDelta);
  const std::vector<double> zero(c.n * c.n, 0.0);
  int iterations = 0;
  for (auto _ : state) {
    state.PauseTiming();
    e.set_pressure(zero);
    state.ResumeTiming();
    iterations = e.solve(g, {}).iterations;
  }
  state.counters["iterations"] = iterations;
}
BENCHMARK(BM_HertzCold)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);

void BM_HertzWarm(benchmark::State& state) {
  const Case c(std::size_t(state.range(0)));
  ElasticPatch e(c.n, c.n, c.d, c.d, kEStar, planning(), threads());
  const auto g0 = c.at(kDelta), g1 = c.at(1.01 * kDelta);
  e.solve(g0, {});
  std::vector<double> start(e.pressure_Pa().begin(), e.pressure_Pa().end());
  // Once untimed: the first solve on a sub-patch size plans its transforms (as the
  // patch's own are planned at construction).
  e.solve(g1, {});
  int iterations = 0;
  for (auto _ : state) {
    state.PauseTiming();
    e.set_pressure(start);
    state.ResumeTiming();
    iterations = e.solve(g1, {}).iterations;
  }
  state.counters["iterations"] = iterations;
}
BENCHMARK(BM_HertzWarm)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);

// The femto micro-trailing-pad slider (configs/femto_mtp.toml, 257 x 257 nodes) at
// 0.5 nm with the contact datum 3 nm up: the pad touches over ~110 um^2. One
// evaluation of the contact through SurfaceForces (patch, gap sampling, solve, force
// transfer), warm-started from the solution at a spacing 0.01 nm larger.
void BM_FemtoPadWarm(benchmark::State& state) {
  static hdisim::PluginRegistry registry = hdisim::PluginRegistry::with_defaults();
  const auto config = hdisim::load_config(hdisim::run_schema(), std::filesystem::path(HDISIM_SOURCE_DIR) / "configs" / "femto_mtp.toml",
                                          {"contact.model=\"influence_coefficient\"", "contact.offset_m=3e-9",
                                           "attitude.fh_m=0.5e-9"},
                                          registry);
  auto c = hdisim::make_case(config, registry);
  const auto s = c.solver->solve(c.attitude);
  std::vector<double> near(s.spacing_m);
  for (double& v : near) v += 1e-11;
  hdisim::SurfaceLoads loads;
  c.surface->evaluate(near, {}, loads);
  const auto warm = c.contact.get()->state();
  c.surface->evaluate(s.spacing_m, {}, loads);  // once untimed (plans the sub-patch)
  for (auto _ : state) {
    state.PauseTiming();
    c.contact.get()->restore(warm);
    state.ResumeTiming();
    c.surface->evaluate(s.spacing_m, {}, loads);
  }
  state.counters["iterations"] = loads.contact_report.iterations;
  state.counters["force_mN"] = loads.contact.fz_N * 1e3;
}
BENCHMARK(BM_FemtoPadWarm)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
