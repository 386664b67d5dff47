// --set SECTION.KEY=VALUE: written into the parsed document before validation, so
// an override is checked exactly like the line it replaces.
#pragma once

#include <string>
#include <toml++/toml.h>
#include <vector>

#include "hdisim/config/diagnostics.hpp"

namespace hdisim::config_detail {

// VALUE is TOML (1e-9, true, "text", [1, 2]); anything that does not parse as a
// TOML value and does not look like one (quote, bracket, brace) is a bare string.
// `origins` (empty, or one per override) says where each was written, for messages.
void apply_overrides(toml::table& root, const std::vector<std::string>& overrides, Diagnostics& diag,
                     const std::vector<OverrideOrigin>& origins = {});

}  // namespace hdisim::config_detail
