#include "hdisim/config/run_config.hpp"

#include <stdexcept>

#include "hdisim/plugin/suggest.hpp"

namespace hdisim {

const Params& RunConfig::section(const std::string& name) const {
  auto it = sections.find(name);
  if (it != sections.end()) return it->second;
  std::vector<std::string> known;
  for (const auto& s : sections) known.push_back(s.first);
  throw std::out_of_range("config has no section [" + name + "]" + did_you_mean_then(name, known, "framework sections: " + join(known), "[", "]"));
}

const PluginChoice* RunConfig::plugin(const std::string& kind) const {
  auto it = plugins.find(kind);
  return it == plugins.end() ? nullptr : &it->second;
}

ValueOrigin RunConfig::origin(const std::string& dotted) const {
  auto it = origins.find(dotted);
  if (it != origins.end()) return it->second;
  return {source.empty() ? path.string() : source, 0, 0};
}

std::filesystem::path RunConfig::resolve(const std::string& path_in_config) const {
  const std::filesystem::path p(path_in_config);
  if (p.empty() || p.is_absolute()) return p;
  const auto base = path.empty() ? std::filesystem::current_path() : std::filesystem::absolute(path).parent_path();
  return (base / p).lexically_normal();
}

}  // namespace hdisim
