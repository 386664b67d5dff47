#include "hdisim/io/output_spec.hpp"

namespace hdisim {

const ParamTable<OutputSpec>& OutputSpec::table() {
  static const ParamTable<OutputSpec> table = [] {
    ParamTable<OutputSpec> t;
    t.string("dir", &OutputSpec::dir,
             "Output folder (relative to the working directory). Empty: out/<config file name>/<command>, "
             "a folder per command (out/femto_mtp/steady, out/femto_mtp/run), so that one config's results "
             "stay apart; -o DIR sets it.");
    t.boolean("plots", &OutputSpec::plots, "Write PNG plots next to the data files.");
    return t;
  }();
  return table;
}

ParamList OutputSpec::params() { return table().list(); }

OutputSpec OutputSpec::from(const Params& p) { return table().read(p); }

}  // namespace hdisim
