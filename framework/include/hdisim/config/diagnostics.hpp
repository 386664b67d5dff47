// Turning a problem found in a config into one ConfigError whose text starts with
// where it came from: "file.toml:12:3: error: ..." for a position in the file,
// "--set slip.cutoff_m=abc: error: ..." for a command-line override (or the
// override's own "study.toml:8:12: error: ..." when it was written in another file),
// "file.toml: error: ..." when there is no position (a key missing from an absent section).
#pragma once

#include <map>
#include <string>
#include <toml++/toml.h>

#include "hdisim/config/run_config.hpp"
#include "hdisim/config/loader.hpp"

namespace hdisim::config_detail {

// Parses a TOML document; a syntax error becomes "source:line:col: error: malformed
// TOML: ..." (a ConfigError), like every other problem with the file.
toml::table parse_toml(std::string_view text, const std::string& source_name);

class Diagnostics {
 public:
  explicit Diagnostics(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }
  // Records that `dotted` ("section.key" or "section") was written by override `text`,
  // given on the command line or, when `origin.file` is set, at that file position.
  void set_override(const std::string& dotted, const std::string& text, const OverrideOrigin& origin = {});
  bool from_override(const std::string& dotted) const { return overrides_.count(dotted) != 0; }

  // `dotted` picks the override (if any) that wrote the value; otherwise `where`
  // (a key's or value's source region) gives the line and column.
  // Where the value of `dotted` at `where` came from, as the messages name it.
  ValueOrigin origin(const std::string& dotted, const toml::source_region& where) const;

  [[noreturn]] void fail(const std::string& dotted, const toml::source_region& where,
                         const std::string& message) const;
  [[noreturn]] void fail_at_line(const std::string& dotted, int line, int column, const std::string& message) const;

 private:
  struct Written {
    std::string shown;  // the message prefix: "--set text" or "file:line:col"
    OverrideOrigin origin;
  };
  std::string source_;
  std::map<std::string, Written> overrides_;
};

}  // namespace hdisim::config_detail
