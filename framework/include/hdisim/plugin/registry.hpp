// Run-time plugin discovery and creation (Boost.DLL). Every plugin, built-in or
// third-party, is a shared library found on the search path: the built-in folder
// next to the executable, then $HDISIM_PLUGIN_PATH, then [plugins] search_path.
//
// Loading a library reads only its metadata record first; a library built for another
// SDK ABI or compiler, declaring an unknown kind, or reusing a (kind, name) already
// registered from another file is refused with a PluginError naming the file(s) and
// both sides of the mismatch. Loading the same file twice is a no-op.
#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

#include "hdisim/params.hpp"
#include "hdisim/plugin.hpp"

namespace hdisim {

class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PluginRecord {
  std::string kind, name, version, description, compiler;
  std::filesystem::path library;
  ParamList params;
};

class PluginRegistry {
 public:
  PluginRegistry();
  ~PluginRegistry();
  PluginRegistry(PluginRegistry&&) noexcept;
  PluginRegistry& operator=(PluginRegistry&&) noexcept;

  // The built-in folder and $HDISIM_PLUGIN_PATH (colon-separated), scanned.
  static PluginRegistry with_defaults();
  // The same with another built-in folder: a caller that is not the executable (the
  // Python module, found by its own location) names the folder it was installed with.
  static PluginRegistry with_defaults(const std::filesystem::path& builtin_dir);

  // Registers every plugin library in `dir` (non-recursive; *.so, in name order). A
  // plugin folder holds plugins only: a library that is not an hdisim plugin, or is
  // refused (ABI, compiler, duplicate name), throws PluginError naming the file and
  // the reason, leaving the libraries before it registered. A missing folder throws.
  void scan(const std::filesystem::path& dir);
  // Registers one library file. The reference is valid until the next registration.
  const PluginRecord& add_library(const std::filesystem::path& file);

  const PluginRecord* find(const std::string& kind, const std::string& name) const;
  std::vector<std::string> names(const std::string& kind) const;  // sorted
  const std::vector<PluginRecord>& all() const;  // sorted by (kind, name)
  // Folders scanned so far, in order (for "searched: ..." in messages).
  const std::vector<std::filesystem::path>& search_path() const;

  // Creates the plugin object. The returned object keeps its library loaded, so it
  // stays valid after the registry is gone. `params` is completed with the declared
  // defaults and checked against the declaration (the config loader has normally
  // done so already). Throws PluginError for an unknown name (listing the valid
  // ones), a kind or interface mismatch, a bad parameter, or a failing factory.
  template <class Interface>
  std::shared_ptr<Interface> create(const std::string& kind, const std::string& name,
                                    const Params& params) const {
    return std::static_pointer_cast<Interface>(create_raw(kind, name, params, &typeid(Interface)));
  }

 private:
  std::shared_ptr<void> create_raw(const std::string& kind, const std::string& name,
                                   const Params& params, const std::type_info* iface) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Folder of the built-in plugins: HDISIM_PLUGIN_RELDIR relative to the executable.
std::filesystem::path builtin_plugin_dir();

}  // namespace hdisim
