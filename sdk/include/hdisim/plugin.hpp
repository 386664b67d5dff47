// The plugin contract: every plugin library (built-in or third-party) exports three
// Boost.DLL aliases created by HDISIM_PLUGIN(...). The loader reads the metadata
// record first and refuses the library before calling anything else when the SDK
// ABI version or the compiler differs.
#pragma once

#include <boost/config.hpp>
#include <boost/dll/alias.hpp>

#include "hdisim/params.hpp"
#include "hdisim/plugin_kinds.hpp"

namespace hdisim {

// Bump when any interface in sdk/include/hdisim changes layout or virtual table
// (history: docs/architecture.md, "SDK ABI versions").
inline constexpr int kSdkAbiVersion = 4;

#if defined(__clang__)
#define HDISIM_COMPILER_ID "clang-" BOOST_STRINGIZE(__clang_major__)
#elif defined(__GNUC__)
#define HDISIM_COMPILER_ID "gcc-" BOOST_STRINGIZE(__GNUC__)
#else
#define HDISIM_COMPILER_ID "unknown"
#endif

// Plugin kinds, spelled as in configs (`[slip] model = ...`): kind::slip, kind::contact
// ..., one per line of HDISIM_PLUGIN_KINDS (plugin_kinds.hpp).
namespace kind {
#define HDISIM_KIND_NAME(name, ...) inline constexpr const char* name = #name;
HDISIM_PLUGIN_KINDS(HDISIM_KIND_NAME)
#undef HDISIM_KIND_NAME
}  // namespace kind

struct PluginInfo {
  int abi_version;
  const char* kind;         // one of hdisim::kind
  const char* name;         // unique within its kind, e.g. "fukui_kaneko"
  const char* version;      // the plugin's own version, e.g. "1.0.0"
  const char* description;  // one line
  const char* compiler;     // HDISIM_COMPILER_ID at build time
};

// Exported symbol names (Boost.DLL aliases; import them with import_alias).
inline constexpr const char* kInfoSymbol = "hdisim_plugin_info";
inline constexpr const char* kParamsSymbol = "hdisim_plugin_params";
inline constexpr const char* kCreateSymbol = "hdisim_plugin_create";

using InfoFn = const PluginInfo*();
using ParamsFn = ParamList();
// Factory: `Interface*` of the kind's interface, owned by the caller (the loader
// wraps it so the library outlives the object).
template <class Interface>
using CreateFn = Interface*(const Params&);

}  // namespace hdisim

// Use once in the plugin's .cpp, at namespace scope:
//   HDISIM_PLUGIN(hdisim::SlipModel, MySlip, hdisim::kind::slip, "my_slip", "1.0.0", "One line.")
// `Class` needs a constructor `Class(const hdisim::Params&)` and a static
// `hdisim::ParamList params()`.
#define HDISIM_PLUGIN(Interface, Class, Kind, Name, Version, Description)                 \
  namespace hdisim_plugin_export {                                                          \
  inline const ::hdisim::PluginInfo* info() {                                               \
    static const ::hdisim::PluginInfo record{::hdisim::kSdkAbiVersion, Kind, Name, Version, \
                                             Description, HDISIM_COMPILER_ID};              \
    return &record;                                                                         \
  }                                                                                         \
  inline ::hdisim::ParamList params() { return Class::params(); }                           \
  inline Interface* create(const ::hdisim::Params& p) { return new Class(p); }             \
  }                                                                                         \
  BOOST_DLL_ALIAS(hdisim_plugin_export::info, hdisim_plugin_info)                           \
  BOOST_DLL_ALIAS(hdisim_plugin_export::params, hdisim_plugin_params)                       \
  BOOST_DLL_ALIAS(hdisim_plugin_export::create, hdisim_plugin_create)
