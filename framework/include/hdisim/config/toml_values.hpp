// TOML nodes as declared parameter values, and TOML nodes described for messages.
#pragma once

#include <optional>
#include <string>
#include <toml++/toml.h>

#include "hdisim/params.hpp"

namespace hdisim::config_detail {

// The value when the node has the declared type (an integer is a valid real, and
// an array of numbers a valid real array); nullopt otherwise.
std::optional<ParamValue> to_param_value(const toml::node& node, ParamType type);

// "string \"abc\"", "integer 3", "real 1.5", "boolean true", "array [1, 2]", "table".
std::string describe(const toml::node& node);

// "a real", "an integer", "an array of reals".
std::string with_article(ParamType type);

}  // namespace hdisim::config_detail
