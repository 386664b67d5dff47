// The [output] section: where a command writes its results, and whether with plots.
#pragma once

#include <string>

#include "hdisim/param_table.hpp"
#include "hdisim/params.hpp"

namespace hdisim {

struct OutputSpec {
  std::string dir;  // empty: the command's default folder (results/result_dir.hpp)
  bool plots = true;

  // [output]: one declaration per key (ParamTable; defaults are the initializers above).
  static const ParamTable<OutputSpec>& table();
  static ParamList params();  // the [output] section
  static OutputSpec from(const Params& p);
};

}  // namespace hdisim
