// A CML Air case (Run.dat and Rail.dat, hdisim/geometry/cml_run.hpp, cml_rail.hpp) as
// the text of an hdisim config, each key remembering the CML line it came from so that
// a value hdisim refuses is reported there (`hdisim import cml`: cml_exchange.hpp
// checks and writes it). The mapping rules are in docs/geometry.md.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "hdisim/geometry/cml_rail.hpp"
#include "hdisim/geometry/cml_run.hpp"

namespace hdisim {

// One key of the imported config and where its value came from, so that a value
// hdisim refuses is reported at the CML line that holds it.
struct CmlImportedKey {
  std::string section, key;  // "disk", "rpm"
  std::string file;          // the CML file
  int line = 0;              // 0: not from one line (a rule of the importer)
  std::string field;         // CML's name(s) of the value, e.g. "RPMs"
};

struct CmlImport {
  std::string toml;                    // the config text
  std::vector<std::string> warnings;   // what was ignored or guessed, one line each
  std::vector<CmlImportedKey> keys;    // every key written
  // Plugin sections written, kind -> model (the CLI checks each plugin is loaded).
  std::map<std::string, std::string> plugins;
  const CmlImportedKey* find(const std::string& dotted_key) const;  // "disk.rpm"
  // The config text without the given plugin sections (for checking a config whose
  // plugins are not all loaded in this build).
  std::string toml_without(const std::vector<std::string>& kinds) const;

  struct Section {
    std::string name;
    std::vector<std::string> lines;  // "key = value  # comment" or "# comment"
  };
  std::string header;  // comment lines above the first section
  std::vector<Section> sections;
};

// The hdisim config equivalent to `run` with the geometry `rail`; `abs_in_config` is
// how the config names the rail file (relative to the config's folder if possible),
// `output_dir` its [output] dir (empty: none, each command's default folder). Throws
// GeometryError for what CML runs but hdisim cannot reproduce at all (standard air
// where cml_air throws).
CmlImport cml_to_config(const CmlRun& run, const CmlRailFile& rail, const std::string& abs_in_config,
                        const std::string& output_dir = "");

}  // namespace hdisim
