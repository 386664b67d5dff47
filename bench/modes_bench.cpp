// `hdisim modes` on configs/femto_mtp.toml (the micro-trailing-pad slider in partial
// contact) as the command runs it, on the dynamic grid: the steady state, the linear
// model (surface differences and the film's reduced model) and the modes, with the
// parts' wall times as counters. Issue targets: under 10 s at 257^2 (issue 22), 5 s
// (issue 17). BM_FilmResponse times the film's reduced model alone at a steady state.
#include <benchmark/benchmark.h>

#include <string>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/modes/modes_run.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace {

hdisim::RunConfig config(int n, hdisim::PluginRegistry& registry) {
  return hdisim::load_config(hdisim::run_schema(), std::string(HDISIM_SOURCE_DIR) + "/configs/femto_mtp.toml",
                             {"grid.nx=" + std::to_string(n), "grid.ny=" + std::to_string(n), "output.plots=false"},
                             registry);
}

void BM_ModesMtp(benchmark::State& state) {
  auto registry = hdisim::PluginRegistry::with_defaults();
  registry.scan(HDISIM_PLUGIN_DIR);
  const auto cfg = config(int(state.range(0)), registry);
  for (auto _ : state) {
    state.PauseTiming();
    auto c = hdisim::make_case(cfg, registry, hdisim::CaseUse::dynamic);
    state.ResumeTiming();
    const hdisim::ModesRun r = hdisim::run_modes(c, cfg);
    state.counters["steady_s"] = r.steady_s;
    state.counters["linearise_s"] = r.linearise_s;
    state.counters["film_model_s"] = r.analysis.film_build_s;
    state.counters["modes_s"] = r.analysis.wall_s;
    state.counters["shifts"] = r.analysis.film_shifts;
    state.counters["basis"] = r.analysis.film_basis;
    state.counters["modes"] = double(r.analysis.modes.size());
  }
}

void BM_FilmResponse(benchmark::State& state) {
  auto registry = hdisim::PluginRegistry::with_defaults();
  registry.scan(HDISIM_PLUGIN_DIR);
  const auto cfg = config(int(state.range(0)), registry);
  auto c = hdisim::make_case(cfg, registry, hdisim::CaseUse::dynamic);
  const auto s = hdisim::solve_steady(hdisim::steady_problem(c), c.attitude, {});
  for (auto _ : state) {
    state.PauseTiming();
    c.solver->solve(s.attitude, s.bearing.pressure_Pa);
    state.ResumeTiming();
    hdisim::FilmResponseOptions o;
    o.tolerance = 1e-6;
    const hdisim::FilmResponse f = c.solver->film_response(o);
    state.counters["shifts"] = double(f.shifts().size());
    state.counters["basis"] = f.basis_size();
  }
}

BENCHMARK(BM_ModesMtp)->Arg(129)->Arg(257)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_FilmResponse)->Arg(129)->Arg(257)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
