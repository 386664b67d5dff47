#include "hdisim/study/toml_text.hpp"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace hdisim::study::detail {

namespace {

std::string shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned char>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

bool folder_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
         c == '+' || c == '-';
}

bool looks_like_path(const std::string& s) {
  if (s.find('/') != std::string::npos) return true;
  for (const char* ext : {".toml", ".csv", ".dat", ".json", ".txt", ".h5"}) {
    const std::string e(ext);
    if (s.size() > e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0) return true;
  }
  return false;
}

template <class F>
std::string joined(const toml::array& a, const std::string& sep, F&& each) {
  std::string out;
  for (std::size_t k = 0; k < a.size(); ++k) out += (k ? sep : "") + each(a[k]);
  return out;
}

}  // namespace

std::string toml_text(const toml::node& node) {
  if (auto s = node.as_string()) return quoted(s->get());
  if (auto i = node.as_integer()) return std::to_string(i->get());
  if (auto d = node.as_floating_point()) {
    std::string t = shortest(d->get());
    if (t.find_first_of(".ein") == std::string::npos) t += ".0";  // stays a TOML float
    return t;
  }
  if (auto b = node.as_boolean()) return b->get() ? "true" : "false";
  if (auto a = node.as_array()) return "[" + joined(*a, ", ", [](const toml::node& n) { return toml_text(n); }) + "]";
  if (auto t = node.as_table()) {
    std::string out = "{ ";
    bool first = true;
    for (const auto& [k, v] : *t) {
      out += (first ? "" : ", ") + quoted(std::string(k.str())) + " = " + toml_text(v);
      first = false;
    }
    return out + (first ? "}" : " }");
  }
  std::ostringstream os;  // dates and times: TOML++ writes them as TOML
  node.visit([&](const auto& v) { os << v; });
  return os.str();
}

std::string value_label(const toml::node& node) {
  std::string raw;
  if (auto s = node.as_string()) {
    raw = s->get();
    if (looks_like_path(raw)) raw = std::filesystem::path(raw).stem().string();
  } else if (auto i = node.as_integer()) {
    raw = std::to_string(i->get());
  } else if (auto d = node.as_floating_point()) {
    raw = shortest(d->get());
  } else if (auto a = node.as_array()) {
    raw = joined(*a, "_", [](const toml::node& n) { return value_label(n); });
  } else {
    raw = toml_text(node);
  }
  std::string out;
  for (char c : raw) out += folder_char(c) ? c : '_';
  if (out.empty() || out.front() == '.') out.insert(out.begin(), '_');
  return out;
}

std::string match_key(const toml::node& node) {
  if (auto i = node.as_integer()) return "n:" + shortest(double(i->get()));
  if (auto d = node.as_floating_point()) return "n:" + shortest(d->get());
  if (auto a = node.as_array()) return "a:[" + joined(*a, ",", [](const toml::node& n) { return match_key(n); }) + "]";
  return "v:" + toml_text(node);
}

std::string label_problem(const std::string& label) {
  if (label.empty()) return "a label cannot be empty";
  if (label.front() == '.') return "a label cannot start with '.'";
  for (char c : label)
    if (!folder_char(c)) return "'" + label + "' cannot name a folder: use letters, digits and . _ + -";
  return "";
}

}  // namespace hdisim::study::detail
