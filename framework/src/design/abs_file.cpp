#include "abs_file.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

#include "hdisim/config/diagnostics.hpp"
#include "hdisim/config/toml_values.hpp"
#include "hdisim/core/text_file.hpp"
#include "hdisim/plugin/suggest.hpp"

namespace hdisim::design {

namespace fs = std::filesystem;
using config_detail::describe;

std::string toml_number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  return s;  // "35" stays an integer for integer keys; a real key converts it
}

namespace {

bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Reads "[n]" repeatedly from s at pos.
std::string indices(const std::string& s, std::size_t& pos, std::vector<std::size_t>& out) {
  while (pos < s.size()) {
    if (s[pos] != '[') return "expected [INDEX] after the key, got '" + s.substr(pos) + "'";
    const auto close = s.find(']', pos);
    if (close == std::string::npos) return "unclosed [";
    const std::string n = s.substr(pos + 1, close - pos - 1);
    std::size_t v = 0;
    const auto r = std::from_chars(n.data(), n.data() + n.size(), v);
    if (n.empty() || r.ec != std::errc() || r.ptr != n.data() + n.size())
      return "index '" + n + "' is not a non-negative integer";
    out.push_back(v);
    pos = close + 1;
  }
  if (out.size() > 2) return "at most two indices ([vertex][coordinate])";
  return "";
}

toml::table parse_abs(const fs::path& file) {
  const TextFile f = read_text_file(file);
  if (!f.ok()) throw std::runtime_error("cannot read the ABS file " + file.string() + ": " + f.error);
  return config_detail::parse_toml(f.text, file.string());
}

std::vector<std::string> keys_of(const toml::table& t) {
  std::vector<std::string> k;
  for (const auto& [key, v] : t) k.emplace_back(key.str());
  return k;
}

// The node at t in `root`, or why there is none.
toml::node* locate(toml::table& root, const Target& t, std::string& why) {
  toml::table* table = &root;
  const std::string head = t.key.substr(4, t.key.find_first_of(".[", 4) - 4);
  if (!t.region.empty()) {
    toml::array* a = root[head].as_array();
    if (!a) {
      why = "the ABS file has no array of tables '" + head + "'";
      return nullptr;
    }
    toml::table* chosen = nullptr;
    std::vector<std::string> names;
    std::size_t index = 0;
    const bool numeric = !t.region.empty() && std::all_of(t.region.begin(), t.region.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
    if (numeric) index = std::stoul(t.region);
    for (std::size_t k = 0; k < a->size(); ++k) {
      toml::table* e = (*a)[k].as_table();
      if (!e) continue;
      const std::string name = (*e)["name"].value_or(std::string());
      names.push_back("'" + name + "'");
      if ((numeric && k == index) || (!numeric && name == t.region)) chosen = e;
    }
    if (!chosen) {
      why = "no " + head + " '" + t.region + "' in the ABS file (" + std::to_string(a->size()) + " of them: " + join(names) +
            "; or a 0-based index)";
      return nullptr;
    }
    table = chosen;
  }
  toml::node* n = table->get(t.abs_key);
  if (!n) {
    const auto keys = keys_of(*table);
    why = "no key '" + t.abs_key + "' there" + did_you_mean_then(t.abs_key, keys, "keys: " + join(keys));
    return nullptr;
  }
  for (std::size_t i : t.index) {
    toml::array* a = n->as_array();
    if (!a || i >= a->size()) {
      why = "index " + std::to_string(i) + " is past " + describe(*n);
      return nullptr;
    }
    n = a->get(i);
  }
  if (!n->is_number()) {
    why = "expected a number there, got " + describe(*n) + (n->is_array() ? " (add [INDEX])" : "");
    return nullptr;
  }
  return n;
}

}  // namespace

std::string parse_abs_key(const std::string& key, Target& t) {
  const std::string forms = "expected abs.KEY, abs.KEY[i][j] or abs.ARRAY[NAME or INDEX].KEY[i][j] "
                            "(e.g. abs.base_depth_m, abs.region[trailing pad].polygon_m[0][1])";
  std::size_t pos = 4;
  std::size_t end = pos;
  while (end < key.size() && ident_char(key[end])) ++end;
  if (end == pos) return forms;
  const std::string head = key.substr(pos, end - pos);
  pos = end;
  t.region.clear();
  t.index.clear();
  if (pos < key.size() && key[pos] == '[') {
    const auto close = key.find(']', pos);
    if (close != std::string::npos && close + 1 < key.size() && key[close + 1] == '.') {
      t.region = key.substr(pos + 1, close - pos - 1);
      if (t.region.empty()) return "empty selection []: " + forms;
      pos = close + 2;
      end = pos;
      while (end < key.size() && ident_char(key[end])) ++end;
      if (end == pos) return forms;
      t.abs_key = key.substr(pos, end - pos);
      pos = end;
      const auto why = indices(key, pos, t.index);
      return why.empty() ? "" : why + "; " + forms;
    }
  }
  if (pos < key.size() && key[pos] == '.') return "nested tables are not ABS keys; " + forms;
  t.abs_key = head;
  const auto why = indices(key, pos, t.index);
  return why.empty() ? "" : why + "; " + forms;
}

std::string abs_key_problem(const fs::path& abs_file, const Target& t) {
  try {
    toml::table root = parse_abs(abs_file);
    std::string why;
    locate(root, t, why);
    return why.empty() ? "" : why + " (" + abs_file.filename().string() + ")";
  } catch (const std::exception& e) {
    return e.what();
  }
}

std::optional<double> abs_value(const fs::path& abs_file, const Target& t) {
  toml::table root = parse_abs(abs_file);
  std::string why;
  toml::node* n = locate(root, t, why);
  if (!n) return std::nullopt;
  return n->value<double>();
}

std::string abs_text_at(const Design& d, const std::vector<double>& x) {
  toml::table root = parse_abs(d.abs_file);
  for (std::size_t i = 0; i < d.variables.size(); ++i)
    for (const auto& t : d.variables[i].targets) {
      if (!t.abs) continue;
      std::string why;
      toml::node* n = locate(root, t, why);
      if (!n) throw std::runtime_error(t.key + ": " + why);
      const double v = t.scale * x[i] + t.offset;
      if (auto* f = n->as_floating_point()) *f = v;
      else if (auto* k = n->as_integer()) {
        // The key was written as an integer: keep its type when the value is whole.
        if (v == double(std::int64_t(v))) *k = std::int64_t(v);
        else throw std::runtime_error(t.key + ": an integer in the ABS file cannot take " + toml_number(v));
      }
    }
  std::ostringstream s;
  s << "# ABS file written by hdisim design from " << d.abs_file.filename().string() << "\n" << root << "\n";
  return s.str();
}

std::string write_abs_at(const Design& d, const std::vector<double>& x, const fs::path& scratch) {
  bool any = false;
  for (const auto& v : d.variables)
    for (const auto& t : v.targets) any = any || t.abs;
  if (!any) return "";
  fs::create_directories(scratch);
  const fs::path file = fs::absolute(scratch / "abs.toml");
  std::ofstream(file) << abs_text_at(d, x);
  std::string q = "\"";
  for (char c : file.string()) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

}  // namespace hdisim::design
