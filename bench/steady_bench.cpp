// Steady flying attitude of the CML femto sample (HDISIM_CML_SAMPLE_DIR, set in
// tests/validation/cml_sample.cmake: 5400 rpm, r = 27 mm, skew 0.943 deg, 3.7 g, pitch
// torque 0.65 uN m, Fukui-Kaneko slip, standard air at 25 C) from its run file's
// initial attitude (9 nm, 45 urad, 0), on a 257 x 257 (or --benchmark_filter'd 513)
// grid. Issue target: under 5 s at 257.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "cml_femto_case.hpp"
#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/steady/steady_solver.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace {

void BM_SteadyCmlFemto(benchmark::State& state) {
  const int n = int(state.range(0));
  if (!std::filesystem::exists(std::string(HDISIM_CML_SAMPLE_DIR) + "/Rail.dat")) {
    state.SkipWithError("CML's femto sample not found (HDISIM_CML_SAMPLE_DIR; tools/fetch_cml_sample.sh)");
    return;
  }
  auto registry = hdisim::PluginRegistry::with_defaults();
  registry.scan(HDISIM_PLUGIN_DIR);
  const auto config = hdisim::load_config_text(hdisim::run_schema(), hdisim::bench::cml_femto_config(n), "cml_femto_bench.toml", {}, registry);
  for (auto _ : state) {
    state.PauseTiming();
    // A fresh solver each round: the cold path a user meets, geometry sampling excluded.
    auto c = hdisim::make_case(config, registry);
    state.ResumeTiming();
    const auto r = hdisim::solve_steady(*c.solver, *c.suspension.object, c.attitude, {});
    if (!r.converged) state.SkipWithError("steady attitude did not converge");
    state.counters["fh_tec_nm"] = r.attitude.fh_m * 1e9;
    state.counters["pitch_urad"] = r.attitude.pitch_rad * 1e6;
    state.counters["outer_iterations"] = r.iterations;
    state.counters["newton_iterations"] = r.reynolds_iterations;
  }
}

BENCHMARK(BM_SteadyCmlFemto)->Arg(257)->Arg(513)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
