#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/study/study.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace hdisim::study {

namespace {
// "study.toml:9:11: note: in case 'first_order' (slip.model = "first_order")", at its first axis value.
std::string note(const Study& study, const Case& c) {
  std::string values;
  OverrideOrigin at;
  for (std::size_t a = 0; a < study.axes.size(); ++a) {
    const Axis& axis = study.axes[a];
    if (a == 0) at = axis.value_at[c.value[a]];
    values += (a ? ", " : "") + axis.column() + " = " + axis.values[c.value[a]];
  }
  return at.file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": note: in case '" + c.id +
         "' (" + values + ")";
}
}  // namespace

void check_cases(const Study& study, PluginRegistry& registry) {
  for (const Case& c : study.cases) {
    std::vector<std::string> overrides;
    std::vector<OverrideOrigin> origins;
    for (const Setting& s : c.settings) {
      overrides.push_back(s.text());
      origins.push_back(s.origin);
    }
    if (!study.threads_key.empty()) {
      overrides.push_back(study.threads_key + "=" + std::to_string(study.threads));
      origins.push_back(study.threads_at);
    }
    try {
      const RunConfig config = load_config(run_schema(), study.base, overrides, registry, origins);
      // What the command builds before it solves: plugins (their own cross-checks),
      // the ABS file, the grid. A case with a missing ABS file fails here, not later.
      check_case(config, registry);
    } catch (const ConfigError& e) {
      if (e.file() == study.file.string()) throw;
      // A problem in the base config that only this case's values expose.
      throw ConfigError(std::string(e.what()) + "\n" + note(study, c), e.file(), e.line(), e.column(), e.key());
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string(e.what()) + "\n" + note(study, c));
    }
  }
}

}  // namespace hdisim::study
