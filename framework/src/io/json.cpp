#include "hdisim/io/json.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "hdisim/io/atomic_file.hpp"

namespace hdisim::io {

using nlohmann::ordered_json;

Json Json::array(std::vector<Json> items) {
  ordered_json a = ordered_json::array();
  for (auto& j : items) a.push_back(std::move(j.value_));
  return Json(std::move(a));
}

Json& Json::set(const std::string& key, Json value) {
  if (!value_.is_object()) throw std::logic_error("Json::set(\"" + key + "\") on a non-object");
  value_[key] = std::move(value.value_);
  return *this;
}

namespace {

std::string pointer_escape(const std::string& key) {  // RFC 6901
  std::string out;
  for (char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return out;
}

// The layout is ours (numeric arrays on one line, like the hand-written writer
// before it); numbers and strings are nlohmann's (shortest text that reads back
// to the same double; correct escaping).
void print(std::string& out, const ordered_json& v, int indent, int depth, const std::string& where) {
  const std::string pad(std::size_t(indent * (depth + 1)), ' '), close(std::size_t(indent * depth), ' ');
  if (v.is_number_float() && !std::isfinite(v.get<double>()))
    throw std::runtime_error("refusing to write a non-finite number (" + std::to_string(v.get<double>()) +
                             ") to JSON at " + (where.empty() ? "/" : where) +
                             "; a result that is undefined must be written as null explicitly");
  if (v.is_object()) {
    if (v.empty()) {
      out += "{}";
      return;
    }
    out += '{';
    bool first = true;
    for (const auto& [key, item] : v.items()) {
      out += first ? "\n" : ",\n";
      first = false;
      out += pad + ordered_json(key).dump() + ": ";
      print(out, item, indent, depth + 1, where + "/" + pointer_escape(key));
    }
    out += "\n" + close + "}";
  } else if (v.is_array()) {
    const bool flat = std::all_of(v.begin(), v.end(), [](const ordered_json& e) { return e.is_number(); });
    out += '[';
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (k) out += flat ? ", " : ",";
      if (!flat) out += "\n" + pad;
      print(out, v[k], indent, depth + 1, where + "/" + std::to_string(k));
    }
    if (!flat && !v.empty()) out += "\n" + close;
    out += ']';
  } else {
    out += v.dump();
  }
}

}  // namespace

std::string Json::dump(int indent) const {
  std::string out;
  print(out, value_, indent, 0, "");
  return out + "\n";
}

void Json::write(const std::filesystem::path& file) const { write_text_atomically(file, dump()); }

ordered_json parse_json(const std::string& text, const std::string& source_name) {
  try {
    return ordered_json::parse(text);
  } catch (const ordered_json::parse_error& e) {
    // e.byte is 1-based: the character at which parsing failed.
    const std::size_t at = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    const std::size_t line = 1 + std::size_t(std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n'));
    const std::size_t line_start = text.rfind('\n', at == 0 ? 0 : at - 1);
    const std::size_t column = line_start == std::string::npos || at == 0 ? at + 1 : at - line_start;
    std::string what = e.what();  // "[json.exception.parse_error.101] parse error at line 1, column 3: ..."
    if (auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
    throw std::runtime_error(source_name + ":" + std::to_string(line) + ":" + std::to_string(column) +
                             ": error: malformed JSON: " + what);
  }
}

ordered_json read_json(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": error: cannot read the JSON file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_json(text.str(), file.string());
}

Json param_json(const ParamValue& v) {
  return std::visit([](const auto& x) { return Json(x); }, v);
}

}  // namespace hdisim::io
