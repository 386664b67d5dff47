// `hdisim check CONFIG`'s body: a run short of solving.
#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/config/schema.hpp"
#include "hdisim/results/case_results.hpp"

namespace hdisim {

std::string check_results(const RunConfig& config, const PluginRegistry& registry) {
  SliderCase c = make_case(config, registry);
  check_dynamic_start(config, c);
  ResultDir::check_folder(config);
  std::string summary;
  for (const auto& s : plugin_sections()) {
    const PluginChoice* c = config.plugin(s.kind);
    summary += (summary.empty() ? "" : " ") + s.kind + "=" + (c ? c->name : std::string("off"));
  }
  return summary;
}

}  // namespace hdisim
