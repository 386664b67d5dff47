// Design variables on keys of the ABS file the config names ([slider] abs):
// abs.KEY[i][j] (a top-level key, e.g. abs.base_depth_m) or
// abs.ARRAY[SELECT].KEY[i][j] (a key of one table of an array of tables, chosen by its
// `name` or its 0-based index: abs.region[trailing pad].polygon_m[2][1]).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hdisim/design/design.hpp"

namespace hdisim::design {

// "" when `key` has one of the forms above (t's region, abs_key and index are set), else why not.
std::string parse_abs_key(const std::string& key, Target& t);
// "" when the ABS file has a number at t, else what is there and what could be.
std::string abs_key_problem(const std::filesystem::path& abs_file, const Target& t);
std::optional<double> abs_value(const std::filesystem::path& abs_file, const Target& t);
// The ABS file with every ABS target of the design at x, written to scratch/abs.toml;
// returns its path as a TOML string ("" when the design has no ABS variable).
std::string write_abs_at(const Design& d, const std::vector<double>& x, const std::filesystem::path& scratch);
// The ABS file's table with every ABS target of the design at x.
std::string abs_text_at(const Design& d, const std::vector<double>& x);

// Shortest round-trip decimal of a real ("0.035", "1e-09").
std::string toml_number(double v);
// The config with [set] and the variables at x (an ABS file written under scratch).
RunConfig config_at(const Design& d, PluginRegistry& registry, const std::vector<double>& x,
                    const std::filesystem::path& scratch, const std::vector<std::string>& extra = {});

}  // namespace hdisim::design
