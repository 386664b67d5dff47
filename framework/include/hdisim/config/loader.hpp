// Reading a run config (TOML) into a validated RunConfig. Every error names the
// file, line and column, the key, what was expected and, where it applies, the
// valid choices (with a did-you-mean for near misses).
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "hdisim/config/run_config.hpp"
#include "hdisim/config/schema.hpp"
#include "hdisim/plugin/registry.hpp"

namespace hdisim {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& message, std::string file, int line, int column, std::string key)
      : std::runtime_error(message), file_(std::move(file)), line_(line), column_(column), key_(std::move(key)) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }     // 0 when not from a file position (e.g. --set)
  int column() const { return column_; }
  const std::string& key() const { return key_; }  // dotted, e.g. "slip.cutoff_m"

 private:
  std::string file_;
  int line_, column_;
  std::string key_;
};

// A problem with a value that passed the loader's checks but not a later one (a
// grid too big for the memory, a file that cannot be read): a ConfigError whose
// text starts where the value was written, "run.toml:12:6: error: message" (or the
// --set / -o that wrote it, or the file alone for a default).
[[noreturn]] void fail_at(const RunConfig& config, const std::string& dotted, const std::string& message);
// Where an override was written when it is not a command-line --set: a problem with
// it is reported at "file:line:col" instead of "--set section.key=value" (a study
// file's axis values are overrides of its base config).
struct OverrideOrigin {
  std::string file;
  int line = 0, column = 0;
};

// `schema` lists the framework sections (run_schema() in sections/run_schema.hpp for a
// run config). `overrides` are "section.key=value" strings (the CLI's --set), value in TOML syntax
// (numbers, true/false, "strings" or bare words, [arrays]). Plugins named by the
// config's [plugins] search_path are added to `registry` before validation.
// `origins`, when given, has one entry per override (an empty `file`: a --set).
RunConfig load_config(const ConfigSchema& schema, const std::filesystem::path& file,
                      const std::vector<std::string>& overrides, PluginRegistry& registry,
                      const std::vector<OverrideOrigin>& origins = {});
RunConfig load_config_text(const ConfigSchema& schema, std::string_view toml, const std::string& source_name,
                           const std::vector<std::string>& overrides, PluginRegistry& registry);

// The string at `dotted` ("output.dir") of the file with the overrides applied (those
// that apply), nothing else read or checked: what a config that does not load says
// about where its command would have written. nullopt when the file cannot be read or
// parsed, or the value is absent or no string.
std::optional<std::string> unchecked_string(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                                            const std::string& dotted);

}  // namespace hdisim
