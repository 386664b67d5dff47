#include "hdisim/dynamics/dynamic_run.hpp"

namespace hdisim {

DynamicRun make_run(const RunConfig& config, const PluginRegistry& registry, const std::filesystem::path& output_dir,
                    bool resume) {
  DynamicRun run{make_case(config, registry, CaseUse::dynamic), {}};
  if (!resume) check_dynamic_start(config, run.c);
  run.setup.dynamics = DynamicsOptions::from(config.section("dynamics"));
  run.setup.steady = SteadyOptions::from(config.section("steady"));
  run.setup.output_dir = output_dir;
  run.setup.resume = resume;
  return run;
}

}  // namespace hdisim
