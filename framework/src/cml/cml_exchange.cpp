#include "hdisim/cml/cml_exchange.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "hdisim/adhesion_model.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/config/reference.hpp"
#include "hdisim/contact_model.hpp"
#include "hdisim/core/slider.hpp"
#include "hdisim/disk_profile.hpp"
#include "hdisim/friction_law.hpp"
#include "hdisim/geometry/abs_geometry.hpp"
#include "hdisim/geometry/geometry_error.hpp"
#include "hdisim/geometry/load.hpp"
#include "hdisim/plugin.hpp"
#include "hdisim/reynolds/shear_options.hpp"
#include "hdisim/slip_model.hpp"
#include "hdisim/suspension_model.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace hdisim {

namespace fs = std::filesystem;

namespace {


fs::path canonical_or_self(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(fs::absolute(p), ec);
  return ec ? p : c;
}

bool same_file(const fs::path& a, const fs::path& b) { return canonical_or_self(a) == canonical_or_self(b); }

// Refuses `target` when it is one of the inputs, or exists and `force` is not given.
void check_target(const fs::path& target, const std::vector<std::pair<fs::path, std::string>>& inputs, bool force,
                  const std::string& option) {
  for (const auto& [in, what] : inputs)
    if (same_file(target, in))
      throw GeometryError(target.string(), 0, option,
                          "refusing to write over " + what + " (" + in.string() + "), an input of this command; "
                          "choose another " + option);
  if (fs::exists(target) && !force)
    throw GeometryError(target.string(), 0, option,
                        "the file exists; pass --force to overwrite it, or choose another " + option);
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw GeometryError(file.string(), 0, "", "cannot write the file");
  out << text;
  if (!out) throw GeometryError(file.string(), 0, "", "failed writing the file");
}

// What `check` does after validating the tables: create every chosen plugin, so that
// a factory's own cross-parameter checks run.
void create_plugin(const PluginRegistry& registry, const PluginChoice& c) {
  if (c.kind == kind::slip) registry.create<SlipModel>(c.kind, c.name, c.params);
  else if (c.kind == kind::suspension) registry.create<SuspensionModel>(c.kind, c.name, c.params);
  else if (c.kind == kind::contact) registry.create<ContactModel>(c.kind, c.name, c.params);
  else if (c.kind == kind::adhesion) registry.create<AdhesionModel>(c.kind, c.name, c.params);
  else if (c.kind == kind::friction) registry.create<FrictionLaw>(c.kind, c.name, c.params);
  else if (c.kind == kind::disk_profile) registry.create<DiskProfile>(c.kind, c.name, c.params);
}

// "FILE:L:C: error: [disk] rpm: expected ..." -> "[disk] rpm: expected ..."
std::string after_error(const std::string& what) {
  const auto at = what.find("error: ");
  return at == std::string::npos ? what : what.substr(at + 7);
}

[[noreturn]] void refuse_imported(const CmlImport& imp, const std::string& dotted, const std::string& message) {
  const CmlImportedKey* k = imp.find(dotted);
  if (!k) throw std::runtime_error("the imported config is refused: " + message);
  throw GeometryError(k->file, k->line, k->field, "hdisim cannot run this value: " + message);
}

}  // namespace

void check_import(const CmlImport& imported, const std::string& config_name, const fs::path& config_dir,
                  PluginRegistry& registry, std::vector<std::string>& warnings) {
  std::vector<std::string> missing;
  for (const auto& [kind, model] : imported.plugins)
    if (!registry.find(kind, model)) {
      missing.push_back(kind);
      warnings.push_back("[" + kind + "] model = \"" + model + "\": this build has no such plugin, so the section "
                         "is written but not checked; `hdisim check` refuses the config until the plugin is found "
                         "(--plugin-path, $HDISIM_PLUGIN_PATH)");
    }
  RunConfig cfg;
  try {
    cfg = load_config_text(run_schema(), imported.toml_without(missing), config_name, {}, registry);
  } catch (const ConfigError& e) {
    refuse_imported(imported, e.key(), after_error(e.what()));
  }
  for (const auto& [kind, choice] : cfg.plugins) {
    try {
      create_plugin(registry, choice);
    } catch (const std::exception& e) {
      refuse_imported(imported, kind + ".model", "[" + kind + "] " + choice.name + ": " + e.what());
    }
  }
  make_geometry(SliderSpec::from(cfg.section("slider")), config_dir);  // GeometryError names the rail file
}

std::vector<std::string> import_cml_files(const fs::path& run_file, const fs::path& rail_file,
                                          const fs::path& config_file, bool force, PluginRegistry& registry) {
  check_target(config_file, {{run_file, "the CML run file"}, {rail_file, "the CML rail file"}}, force, "-o");
  const CmlRun run = read_cml_run(run_file);
  const CmlRailFile rail = read_cml_rail(rail_file);
  // The rail file named from the config's folder, so the pair can move together.
  const fs::path dir = canonical_or_self(fs::absolute(config_file).parent_path());
  const fs::path railp = canonical_or_self(rail_file);
  const fs::path rel = railp.lexically_relative(dir);
  const std::string abs_in_config = (rel.empty() ? railp : rel).generic_string();
  CmlImport imp = cml_to_config(run, rail, abs_in_config);
  std::vector<std::string> warnings = imp.warnings;
  check_import(imp, config_file.string(), dir, registry, warnings);
  write_text(config_file, imp.toml);
  return warnings;
}

std::vector<fs::path> write_cml_files(const CmlExport& e, const fs::path& dir, bool force,
                                      const std::vector<fs::path>& inputs) {
  std::vector<std::pair<fs::path, std::string>> in;
  for (const auto& p : inputs) in.push_back({p, "an input"});
  const fs::path rail = dir / "Rail.dat", run = dir / "Run.dat";
  check_target(rail, in, force, "-o");
  check_target(run, in, force, "-o");
  const std::string rail_text = write_cml_rail(e.rail), run_text = write_cml_run(e.run);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw GeometryError(dir.string(), 0, "-o", "cannot create the folder: " + ec.message());
  write_text(rail, rail_text);
  write_text(run, run_text);
  return {rail, run};
}

CmlExportFiles export_cml_files(const RunConfig& config, const PluginRegistry& registry, const fs::path& dir,
                                bool force) {
  CmlExportFiles out{cml_from_config(config, registry), {}};
  std::vector<fs::path> inputs = {config.path};
  const std::string abs = config.section("slider").string("abs");
  if (!abs.empty()) inputs.push_back(config.resolve(abs));
  out.files = write_cml_files(out.exported, dir, force, inputs);
  return out;
}

}  // namespace hdisim
