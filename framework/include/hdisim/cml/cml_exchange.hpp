// Exchanging cases with Berkeley CML Air: `hdisim import cml` and `hdisim export cml`.
// The file formats and the mapping rules are the geometry system's
// (hdisim/geometry/cml_run.hpp, cml_rail.hpp; docs/geometry.md); this layer checks
// what is written as `hdisim check` would and keeps the commands from writing over
// their own inputs.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hdisim/config/run_config.hpp"
#include "hdisim/geometry/cml_rail.hpp"
#include "hdisim/cml/cml_import.hpp"
#include "hdisim/geometry/cml_run.hpp"
#include "hdisim/plugin/registry.hpp"

namespace hdisim {

// Reads RUN and RAIL, translates them, validates the config against every declaration
// and plugin (as `check`), and writes it. A value hdisim refuses is reported as a
// GeometryError at the CML line that holds it. Refuses to write over RUN or RAIL, and
// over any existing file unless `force`. Returns the warnings.
std::vector<std::string> import_cml_files(const std::filesystem::path& run_file,
                                          const std::filesystem::path& rail_file,
                                          const std::filesystem::path& config_file, bool force,
                                          PluginRegistry& registry);

// Validates the text of an imported config as `check` would; throws GeometryError at
// the CML line of a refused value. Plugin sections whose model this build lacks are
// left out of the check and reported as warnings (appended to `warnings`).
void check_import(const CmlImport& imported, const std::string& config_name, const std::filesystem::path& config_dir,
                  PluginRegistry& registry, std::vector<std::string>& warnings);

struct CmlExport {
  CmlRun run;
  CmlRailFile rail;
  std::vector<std::string> notes;  // what CML Air will do differently, one line each
};

// The CML case of a validated config: everything `import cml` reads. Throws
// std::runtime_error naming the config file, line and key of what CML Air's files
// cannot express (a slip model, contact or adhesion model CML does not have, a disk
// profile, plugin parameters without a CML counterpart).
CmlExport cml_from_config(const RunConfig& config, const PluginRegistry& registry);

// Writes DIR/Rail.dat and DIR/Run.dat (creating DIR). Refuses to write over any of
// `inputs`, and over existing files unless `force`. Returns the two paths.
std::vector<std::filesystem::path> write_cml_files(const CmlExport& e, const std::filesystem::path& dir, bool force,
                                                   const std::vector<std::filesystem::path>& inputs);

// `hdisim export cml`: cml_from_config, then write_cml_files into DIR, refusing to
// write over the config and its ABS file. Returns the export (its notes for stderr)
// and the two paths written.
struct CmlExportFiles {
  CmlExport exported;
  std::vector<std::filesystem::path> files;
};
CmlExportFiles export_cml_files(const RunConfig& config, const PluginRegistry& registry,
                                const std::filesystem::path& dir, bool force);

}  // namespace hdisim
