// `hdisim export cml CONFIG -o DIR`: a config as CML Air's Rail.dat and Run.dat, the
// inverse of `hdisim import cml` (docs/geometry.md).
#include <iostream>

#include "hdisim/cli/cli.hpp"
#include "hdisim/cml/cml_exchange.hpp"
#include "hdisim/cli/command.hpp"
#include "hdisim/results/result_dir.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace hdisim::cli {
namespace {

CommandSpec spec() {
  CommandSpec s{"export", "Write a config as another simulator's input files (`export cml CONFIG -o DIR`).",
                "`hdisim export cml CONFIG -o DIR` writes DIR/Rail.dat and DIR/Run.dat in CML Air 8's format: the "
                "ABS (a native ABS file becomes rails in the same painting order, planar regions become ramps), the "
                "air (use_standard_air = 0 with the config's values), disk, grid size and refinement bands, initial "
                "attitude, slip model, the linear suspension's static load, contact, friction and intermolecular "
                "force: everything `hdisim import cml` reads. What CML's files cannot express (a slip model CML "
                "does not have, such as fk_wu_bogy; other contact or adhesion models; a disk profile; plugin "
                "parameters off their defaults without a CML counterpart) is refused with the config line and key; "
                "what CML will do differently (grid rounding, the air shear's mean free path) is reported on "
                "stderr. Without -o, DIR is the config's [output] dir, or out/<config name>/export. Existing files "
                "need --force."};
  s.positionals = {{"FORMAT", "output format: cml", true}, {"CONFIG", "run configuration (TOML)", true}};
  add_set_option(s, "SECTION.KEY=VALUE", "override a config value; VALUE in TOML syntax, bare words are strings");
  s.options.push_back({"output", 'o', "DIR", "folder for Rail.dat and Run.dat (default: [output] dir, or out/<config name>/export)"});
  s.options.push_back({"force", 0, "", "overwrite DIR/Rail.dat and DIR/Run.dat if they exist"});
  add_plugin_path_option(s);
  return s;
}

int run(const ParsedArgs& args, std::ostream& out) {
  if (args.positional(0) != "cml")
    throw UsageError("unknown export format '" + args.positional(0) + "' (known: cml)");
  PluginRegistry registry = make_registry(args);
  const RunConfig config = load_config(run_schema(), args.positional(1), args.values("set"), registry);
  const std::filesystem::path dir = args.value("output") ? std::filesystem::path(*args.value("output"))
                                                          : output_dir(config, "export");
  const CmlExportFiles e = export_cml_files(config, registry, dir, args.flag("force"));
  for (const auto& n : e.exported.notes) std::cerr << "note: " << n << "\n";
  out << "wrote " << e.files[0].string() << " and " << e.files[1].string() << " (CML Air 8 format)\n";
  return kExitOk;
}

}  // namespace

Command export_command() { return {spec, run}; }

}  // namespace hdisim::cli
