#include "hdisim/config/diagnostics.hpp"

#include "hdisim/config/loader.hpp"

namespace hdisim::config_detail {

toml::table parse_toml(std::string_view text, const std::string& source_name) {
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& at = e.source().begin;
    const int line = static_cast<int>(at.line), column = static_cast<int>(at.column);
    throw ConfigError(source_name + ":" + std::to_string(line) + ":" + std::to_string(column) +
                          ": error: malformed TOML: " + std::string(e.description()),
                      source_name, line, column, "");
  }
}

void Diagnostics::set_override(const std::string& dotted, const std::string& text, const OverrideOrigin& origin) {
  std::string shown = "--set " + text;
  if (!origin.file.empty()) {
    shown = origin.file;
    if (origin.line > 0) shown += ":" + std::to_string(origin.line) + ":" + std::to_string(origin.column);
  }
  // A key is named by the override whose value it holds, the last one; a section by
  // the first override, the one that created it.
  if (dotted.find('.') != std::string::npos) overrides_.insert_or_assign(dotted, Written{shown, origin});
  else overrides_.emplace(dotted, Written{shown, origin});
}

ValueOrigin Diagnostics::origin(const std::string& dotted, const toml::source_region& where) const {
  if (auto it = overrides_.find(dotted); it != overrides_.end())
    return {it->second.shown, it->second.origin.line, it->second.origin.column};
  const int line = static_cast<int>(where.begin.line), column = static_cast<int>(where.begin.column);
  if (line <= 0) return {source_, 0, 0};
  return {source_ + ":" + std::to_string(line) + ":" + std::to_string(column), line, column};
}

void Diagnostics::fail(const std::string& dotted, const toml::source_region& where,
                       const std::string& message) const {
  fail_at_line(dotted, static_cast<int>(where.begin.line), static_cast<int>(where.begin.column), message);
}

void Diagnostics::fail_at_line(const std::string& dotted, int line, int column, const std::string& message) const {
  if (auto it = overrides_.find(dotted); it != overrides_.end()) {
    const OverrideOrigin& o = it->second.origin;
    throw ConfigError(it->second.shown + ": error: " + message, o.file.empty() ? source_ : o.file, o.line, o.column,
                      dotted);
  }
  if (line > 0)
    throw ConfigError(source_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + message,
                      source_, line, column, dotted);
  throw ConfigError(source_ + ": error: " + message, source_, 0, 0, dotted);
}

}  // namespace hdisim::config_detail
