// The plugin kinds this hdisim knows and the SDK interface each one creates, from the
// SDK's one list (HDISIM_PLUGIN_KINDS, hdisim/plugin_kinds.hpp). A plugin declaring
// another kind is refused at load time, and create<Interface>() checks the requested
// interface against this table before calling a factory.
#pragma once

#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

namespace hdisim {

struct PluginKind {
  const char* name;            // as in configs and PluginInfo::kind
  const std::type_info* interface;
  const char* interface_name;  // for messages: "hdisim::SlipModel"
  const char* noun;            // for messages: "slip model"
  const char* default_model;   // nullptr: off unless a config chooses one
  const char* doc;             // of its config section
};

const std::vector<PluginKind>& plugin_kinds();
const PluginKind* find_plugin_kind(std::string_view name);  // nullptr when unknown
std::vector<std::string> plugin_kind_names();               // sorted

}  // namespace hdisim
