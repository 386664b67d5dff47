// One table checked against one ParamList: every key declared, every value of the
// declared type and in range, every required key present; defaults filled.
#pragma once

#include <functional>
#include <set>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "hdisim/config/diagnostics.hpp"
#include "hdisim/config/run_config.hpp"
#include "hdisim/params.hpp"

namespace hdisim::config_detail {

struct SectionRef {
  std::string name;              // "air", "slip", "slip.fk_wu_bogy": the table as messages name it
  const toml::table* table;      // nullptr when the config omits the section
  std::set<std::string> extra_keys;  // handled by the caller (a plugin section's `model`)
  // When set, only the keys it accepts are this section's (a plugin section's flat
  // keys that belong to another model, its sub-tables); the others are skipped.
  std::function<bool(const std::string& key)> owns;
};

// Records where each value given in the table was written into `origins` (dotted keys).
Params validate_section(const SectionRef& section, const ParamList& declared, const Diagnostics& diag,
                        std::map<std::string, ValueOrigin>* origins = nullptr);
// One set of parameters given in several tables (a plugin's flat keys and its
// sub-table): a key in two of them is an error unless the later one was written by an
// override, which wins. Required keys missing from all are reported at the first table.
Params validate_sections(const std::vector<SectionRef>& parts, const ParamList& declared, const Diagnostics& diag,
                         std::map<std::string, ValueOrigin>* origins = nullptr);

// The table's entries in the order they appear in the file; entries without a
// position (written by --set) last, in key order.
std::vector<std::pair<std::string, const toml::node*>> in_source_order(const toml::table& table);
// The source position of key `name` of `table` (for messages about the key itself).
toml::source_region key_region(const toml::table& table, const std::string& name);

}  // namespace hdisim::config_detail
