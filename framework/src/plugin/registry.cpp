#include "hdisim/plugin/registry.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <map>
#include <tuple>

#include "hdisim/plugin/kinds.hpp"
#include "hdisim/plugin/suggest.hpp"
#include "hdisim/adhesion_model.hpp"
#include "hdisim/contact_model.hpp"
#include "hdisim/disk_profile.hpp"
#include "hdisim/friction_law.hpp"
#include "hdisim/slip_model.hpp"
#include "hdisim/suspension_model.hpp"

namespace hdisim {

namespace fs = std::filesystem;
namespace dll = boost::dll;
using Library = std::shared_ptr<const dll::shared_library>;

namespace {

std::string quoted(const fs::path& p) { return p.string(); }

Library open_library(const fs::path& file) {
  dll::fs::error_code ec;
  // rtld_now: a plugin with unresolved symbols is refused here, not at its first call.
  auto lib = std::make_shared<dll::shared_library>(dll::fs::path(file.string()), ec, dll::load_mode::rtld_now);
  if (ec) {
    const char* reason = ::dlerror();
    throw PluginError("cannot load plugin library " + quoted(file) + ": " + (reason ? reason : ec.message()));
  }
  return lib;
}

const PluginInfo& read_info(const dll::shared_library& lib, const fs::path& file) {
  if (!lib.has(kInfoSymbol))
    throw PluginError("library " + quoted(file) + " is not an hdisim plugin: it exports no '" + kInfoSymbol +
                      "' alias (build it with HDISIM_PLUGIN(...) from hdisim/plugin.hpp)");
  const PluginInfo* info = lib.get_alias<InfoFn>(kInfoSymbol)();
  if (!info) throw PluginError("plugin " + quoted(file) + " returned no metadata record");
  return *info;
}

std::string text(const char* s) { return s ? s : ""; }

// Everything that must hold before any plugin code other than the metadata runs.
void check_compatible(const PluginInfo& info, const fs::path& file) {
  if (info.abi_version != kSdkAbiVersion)
    throw PluginError("plugin " + quoted(file) + " was built for hdisim SDK ABI " +
                      std::to_string(info.abi_version) + ", this hdisim has ABI " +
                      std::to_string(kSdkAbiVersion) + "; rebuild it against this SDK");
  if (text(info.compiler) != HDISIM_COMPILER_ID)
    throw PluginError("plugin " + quoted(file) + " was built with compiler " + text(info.compiler) +
                      ", this hdisim with " + HDISIM_COMPILER_ID + "; rebuild it with the same compiler");
  if (!find_plugin_kind(text(info.kind)))
    throw PluginError("plugin " + quoted(file) + " declares unknown kind '" + text(info.kind) +
                      "'; known kinds: " + join(plugin_kind_names()));
  if (text(info.name).empty()) throw PluginError("plugin " + quoted(file) + " declares an empty name");
}

void check_exports(const dll::shared_library& lib, const fs::path& file) {
  for (const char* symbol : {kParamsSymbol, kCreateSymbol})
    if (!lib.has(symbol))
      throw PluginError("plugin " + quoted(file) + " exports no '" + std::string(symbol) +
                        "' alias (build it with HDISIM_PLUGIN(...) from hdisim/plugin.hpp)");
}

template <class Interface>
std::shared_ptr<void> make_object(const Library& lib, const Params& params) {
  Interface* raw = lib->get_alias<CreateFn<Interface>>(kCreateSymbol)(params);
  if (!raw) throw PluginError("factory returned no object");
  // The deleter owns a reference to the library: the object's code and vtable live
  // there, so the library may only unload after the object is destroyed.
  return std::shared_ptr<Interface>(raw, [lib](Interface* p) { delete p; });
}

using Maker = std::shared_ptr<void> (*)(const Library&, const Params&);

Maker maker_for(std::string_view kind) {
  static const std::map<std::string_view, Maker> makers = {
      {kind::slip, &make_object<SlipModel>},
      {kind::suspension, &make_object<SuspensionModel>},
      {kind::contact, &make_object<ContactModel>},
      {kind::adhesion, &make_object<AdhesionModel>},
      {kind::friction, &make_object<FrictionLaw>},
      {kind::disk_profile, &make_object<DiskProfile>},
  };
  auto it = makers.find(kind);
  return it == makers.end() ? nullptr : it->second;
}

Params completed(const PluginRecord& r, const Params& given) {
  const std::string who = r.kind + " plugin '" + r.name + "'";
  Params out;
  for (const auto& [key, value] : given.values()) {
    const ParamSpec* spec = r.params.find(key);
    if (!spec) {
      std::vector<std::string> keys;
      for (const auto& s : r.params.specs()) keys.push_back(s.name);
      throw PluginError(who + ": unknown parameter '" + key + "'" + did_you_mean_then(key, keys, "valid parameters: " + join(keys)));
    }
    if (auto problem = spec->check(value); !problem.empty())
      throw PluginError(who + ": parameter '" + key + "': expected " + problem);
    out.set(key, value);
  }
  for (const auto& spec : r.params.specs()) {
    if (out.has(spec.name)) continue;
    if (spec.required()) throw PluginError(who + ": missing required parameter '" + spec.name + "'");
    out.set(spec.name, *spec.default_value);
  }
  return out;
}

fs::path identity(const fs::path& file) {
  std::error_code ec;
  auto canonical = fs::weakly_canonical(fs::absolute(file), ec);
  return ec ? fs::absolute(file).lexically_normal() : canonical;
}

}  // namespace

struct PluginRegistry::Impl {
  std::vector<PluginRecord> records;  // sorted by (kind, name)
  std::vector<Library> libraries;     // parallel to records
  std::map<fs::path, std::size_t> by_file;  // canonical path -> index; rebuilt on insert
  std::vector<fs::path> searched;

  std::size_t index_of(const std::string& kind, const std::string& name) const {
    for (std::size_t i = 0; i < records.size(); ++i)
      if (records[i].kind == kind && records[i].name == name) return i;
    return records.size();
  }
};

PluginRegistry::PluginRegistry() : impl_(std::make_unique<Impl>()) {}
PluginRegistry::~PluginRegistry() = default;
PluginRegistry::PluginRegistry(PluginRegistry&&) noexcept = default;
PluginRegistry& PluginRegistry::operator=(PluginRegistry&&) noexcept = default;

PluginRegistry PluginRegistry::with_defaults() { return with_defaults(builtin_plugin_dir()); }

PluginRegistry PluginRegistry::with_defaults(const fs::path& builtin) {
  PluginRegistry registry;
  // An installation without built-in plugins is legitimate (an SDK-only package);
  // the "unknown plugin" messages then list the folders searched.
  if (fs::is_directory(builtin)) registry.scan(builtin);
  if (const char* env = std::getenv("HDISIM_PLUGIN_PATH")) {
    std::string_view rest = env;
    while (!rest.empty()) {
      const auto colon = rest.find(':');
      const std::string entry(rest.substr(0, colon));
      rest = colon == std::string_view::npos ? std::string_view() : rest.substr(colon + 1);
      if (entry.empty()) continue;
      if (!fs::is_directory(entry))
        throw PluginError("plugin folder '" + entry + "' from $HDISIM_PLUGIN_PATH does not exist");
      registry.scan(entry);
    }
  }
  return registry;
}

void PluginRegistry::scan(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw PluginError("plugin folder '" + dir.string() + "' does not exist");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().extension() == ".so" && entry.is_regular_file()) files.push_back(entry.path());
  if (ec) throw PluginError("cannot read plugin folder '" + dir.string() + "': " + ec.message());
  std::sort(files.begin(), files.end());
  impl_->searched.push_back(dir);
  for (const auto& f : files) add_library(f);
}

const PluginRecord& PluginRegistry::add_library(const fs::path& file) {
  const fs::path id = identity(file);
  if (auto it = impl_->by_file.find(id); it != impl_->by_file.end()) return impl_->records[it->second];
  if (!fs::is_regular_file(id)) throw PluginError("plugin library " + quoted(file) + " does not exist");

  Library lib = open_library(id);
  const PluginInfo& info = read_info(*lib, id);
  check_compatible(info, id);
  check_exports(*lib, id);

  PluginRecord record{text(info.kind), text(info.name), text(info.version), text(info.description),
                      text(info.compiler), id, {}};
  if (auto i = impl_->index_of(record.kind, record.name); i < impl_->records.size())
    throw PluginError(record.kind + " plugin '" + record.name + "' is defined twice: in " +
                      quoted(impl_->records[i].library) + " and in " + quoted(id));
  record.params = lib->get_alias<ParamsFn>(kParamsSymbol)();

  auto pos = std::lower_bound(impl_->records.begin(), impl_->records.end(), record,
                              [](const PluginRecord& a, const PluginRecord& b) {
                                return std::tie(a.kind, a.name) < std::tie(b.kind, b.name);
                              });
  const auto index = static_cast<std::size_t>(pos - impl_->records.begin());
  impl_->records.insert(pos, std::move(record));
  impl_->libraries.insert(impl_->libraries.begin() + static_cast<std::ptrdiff_t>(index), std::move(lib));
  impl_->by_file.clear();
  for (std::size_t i = 0; i < impl_->records.size(); ++i) impl_->by_file[impl_->records[i].library] = i;
  return impl_->records[index];
}

const PluginRecord* PluginRegistry::find(const std::string& kind, const std::string& name) const {
  const auto i = impl_->index_of(kind, name);
  return i < impl_->records.size() ? &impl_->records[i] : nullptr;
}

std::vector<std::string> PluginRegistry::names(const std::string& kind) const {
  std::vector<std::string> out;
  for (const auto& r : impl_->records)
    if (r.kind == kind) out.push_back(r.name);
  return out;  // records are sorted, so these are too
}

const std::vector<PluginRecord>& PluginRegistry::all() const { return impl_->records; }

const std::vector<fs::path>& PluginRegistry::search_path() const { return impl_->searched; }

std::shared_ptr<void> PluginRegistry::create_raw(const std::string& kind, const std::string& name,
                                                 const Params& params, const std::type_info* iface) const {
  const PluginKind* k = find_plugin_kind(kind);
  if (!k) throw PluginError("unknown plugin kind '" + kind + "'" + did_you_mean_then(kind, plugin_kind_names(), "known kinds: " + join(plugin_kind_names())));
  if (*iface != *k->interface)
    throw PluginError(std::string("a ") + k->noun + " is a " + k->interface_name +
                      ", it cannot be created as another interface");
  const auto i = impl_->index_of(kind, name);
  if (i == impl_->records.size()) {
    const auto valid = names(kind);
    std::vector<std::string> dirs;
    for (const auto& d : impl_->searched) dirs.push_back(d.string());
    throw PluginError("unknown " + std::string(k->noun) + " '" + name + "'" + did_you_mean_then(name, valid, "valid " + std::string(k->noun) + "s: " + join(valid)) +
                      " (plugin folders searched: " + join(dirs) + ")");
  }
  const PluginRecord& r = impl_->records[i];
  const Params full = completed(r, params);
  try {
    return maker_for(kind)(impl_->libraries[i], full);
  } catch (const PluginError& e) {
    throw PluginError(kind + " plugin '" + name + "' (" + quoted(r.library) + "): " + e.what());
  } catch (const std::exception& e) {
    throw PluginError(kind + " plugin '" + name + "' (" + quoted(r.library) + ") refused its parameters: " +
                      e.what());
  }
}

}  // namespace hdisim
