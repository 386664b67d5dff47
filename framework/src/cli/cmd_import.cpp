// `hdisim import cml RUN.dat RAIL.dat -o CONFIG.toml`: a CML Air case as an hdisim
// config (mapping rules: docs/geometry.md), checked as `hdisim check` would.
#include <filesystem>
#include <iostream>

#include "hdisim/cli/cli.hpp"
#include "hdisim/cml/cml_exchange.hpp"
#include "hdisim/cli/command.hpp"
#include "hdisim/cli/run_options.hpp"

namespace hdisim::cli {
namespace {

CommandSpec spec() {
  CommandSpec s{"import", "Turn another simulator's input files into an hdisim config (`import cml RUN RAIL`).",
                "`hdisim import cml RUN.dat RAIL.dat -o CONFIG.toml` reads a Berkeley CML Air run file and its rail "
                "file and writes the equivalent hdisim config: air as CML uses it (use_standard_air = 1 means "
                "standard air at 25 C), slider and ABS (the rail file, named relative to the config), disk rpm, "
                "radius and skew, grid size (as CML rounds it) and refinement bands, initial attitude, slip model, "
                "CML's air shear (ambient mean free path), the linear suspension's load, offsets, torques and "
                "stiffnesses, the intermolecular force (lennard_jones), asperity contact (greenwood_williamson, "
                "chang_etsion_bogy) and Coulomb friction. The config is checked as `hdisim check` would before it "
                "is written; a value hdisim refuses is reported at its line in the CML file. What cannot be "
                "imported is reported as a warning on stderr and noted in the config. The command never writes "
                "over RUN or RAIL, nor over an existing CONFIG without --force."};
  s.positionals = {{"FORMAT", "input format: cml", true},
                   {"RUN", "the CML Air run file (Run.dat)", true},
                   {"RAIL", "the CML Air rail file (Rail.dat)", true}};
  s.options.push_back({"output", 'o', "CONFIG", "config file to write (default: import.toml)"});
  s.options.push_back({"force", 0, "", "overwrite CONFIG if it exists"});
  add_plugin_path_option(s);
  return s;
}

int run(const ParsedArgs& args, std::ostream& out) {
  if (args.positional(0) != "cml")
    throw UsageError("unknown import format '" + args.positional(0) + "' (known: cml)");
  const std::filesystem::path config = args.value("output").value_or("import.toml");
  PluginRegistry registry = make_registry(args);
  const auto warnings = import_cml_files(args.positional(1), args.positional(2), config, args.flag("force"), registry);
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
  out << "wrote " << config.string() << " (" << warnings.size() << " warning" << (warnings.size() == 1 ? "" : "s")
      << "); check it with `hdisim check " << config.string() << "`\n";
  return kExitOk;
}

}  // namespace

Command import_command() { return {spec, run}; }

}  // namespace hdisim::cli
