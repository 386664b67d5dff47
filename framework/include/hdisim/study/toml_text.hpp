// A study's values travel to each case as `--set key=value` text, so they are written
// back as TOML exactly (shortest round-trip numbers); they also name case folders.
#pragma once

#include <string>
#include <toml++/toml.h>

namespace hdisim::study::detail {

// The node as TOML value text: 97, 1e-09, 7200.0, "abs/x.toml", [1.0, 2.0], true.
std::string toml_text(const toml::node& node);

// A name for the value that is safe as a folder name: "abs/femto_mtp_60um.toml" ->
// "femto_mtp_60um" (a path's stem), 7200.0 -> "7200", [1, 2] -> "1_2".
std::string value_label(const toml::node& node);

// Equal for values a config treats as equal (7200 and 7200.0), to match [[case]] where.
std::string match_key(const toml::node& node);

// "" when `label` is usable as a folder name, else why not.
std::string label_problem(const std::string& label);

}  // namespace hdisim::study::detail
