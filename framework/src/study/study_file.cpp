// Reading a study file. Its tables are checked like a config's: the declared ones
// ([study], [slurm]) against a ParamList by the config checker itself, the others
// ([set], [[axis]], [[case]], [plot]) here, with the same diagnostics.
#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>

#include "hdisim/config/diagnostics.hpp"
#include "hdisim/config/section_validator.hpp"
#include "hdisim/config/toml_values.hpp"
#include "hdisim/config/schema.hpp"
#include "hdisim/sections/run_schema.hpp"
#include "hdisim/plugin/suggest.hpp"
#include "hdisim/study/result_schema.hpp"
#include "hdisim/study/study.hpp"
#include "hdisim/text.hpp"
#include "hdisim/study/toml_text.hpp"

namespace hdisim::study {

using namespace config_detail;
namespace fs = std::filesystem;

namespace {

constexpr const char* kAuto = "auto";

// The end of the identifier [A-Za-z_][A-Za-z0-9_]* starting at `at`, or npos. (By hand:
// std::regex draws GCC 12 -Wmaybe-uninitialized false positives in the sanitizer build.)
std::size_t identifier_end(std::string_view s, std::size_t at) {
  auto head = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
  if (at >= s.size() || !head(s[at])) return std::string_view::npos;
  while (++at < s.size() && (head(s[at]) || std::isdigit(static_cast<unsigned char>(s[at])))) {
  }
  return at;
}

bool is_identifier(std::string_view s) { return identifier_end(s, 0) == s.size(); }

const std::vector<std::string> kTopLevel = {"axis", "case", "plot", "set", "slurm", "study"};

OverrideOrigin origin(const std::string& file, const toml::source_region& at) {
  return {file, static_cast<int>(at.begin.line), static_cast<int>(at.begin.column)};
}

std::string where_text(const OverrideOrigin& o) {
  return o.file + ":" + std::to_string(o.line) + ":" + std::to_string(o.column);
}

// Blanks around a study setting's key and value: spaces and tabs only.
std::string trim(const std::string& s) { return text::trim(s, " \t"); }

bool is_config_key(const std::string& s) { return parse_config_key(s).has_value(); }

const char* kKeyForms = "SECTION.KEY = value (a config section and one of its keys, or KIND.MODEL.KEY for a parameter "
                        "of one model of a plugin section)";

struct Entry {
  std::string dotted;
  const toml::node* node;
  toml::source_region at;  // the key
};

struct Reader {
  const Diagnostics& diag;
  std::string file;
  Study out;

  OverrideOrigin at(const toml::source_region& r) const { return origin(file, r); }

  // SECTION.KEY = value entries (KIND.MODEL.KEY for one model's parameter), written
  // as dotted keys (grid.nx = 97), section tables (grid = { nx = 97 }) or quoted keys
  // ("grid.nx" = 97).
  std::vector<Entry> entries(const toml::table& t, const std::string& what) const {
    std::vector<Entry> out;
    collect(t, "", what, out);
    return out;
  }

  void collect(const toml::table& t, const std::string& prefix, const std::string& what, std::vector<Entry>& out) const {
    for (const auto& [k, v] : in_source_order(t)) {
      const std::string dotted = prefix + k;
      if (const toml::table* sub = v->as_table()) {
        const bool deeper_allowed = prefix.empty() || (prefix.find('.') == prefix.size() - 1 &&
                                                       find_plugin_section(prefix.substr(0, prefix.size() - 1)));
        if (!deeper_allowed)
          diag.fail(what, key_region(t, k), what + " " + dotted + ": expected " + kKeyForms + ", got a deeper table");
        collect(*sub, dotted + ".", what, out);
      } else if (is_config_key(dotted)) {
        out.push_back({dotted, v, key_region(t, k)});
      } else {
        diag.fail(what, key_region(t, k), what + " '" + dotted + "': expected " + kKeyForms + ", got " + describe(*v));
      }
    }
  }

  const toml::table& table_entry(const toml::node& n, const std::string& what) const {
    if (!n.is_table()) diag.fail(what, n.source(), what + ": expected a table, got " + describe(n));
    return *n.as_table();
  }

  std::vector<const toml::table*> array_of_tables(const toml::table& root, const std::string& name) const {
    const toml::node* n = root.get(name);
    if (!n) return {};
    const toml::array* a = n->as_array();
    if (!a)
      diag.fail(name, n->source(), "[" + name + "] must be an array of tables: write each one as [[" + name + "]]");
    std::vector<const toml::table*> out;
    for (const auto& e : *a) out.push_back(&table_entry(e, "[[" + name + "]]"));
    return out;
  }

  void only_keys(const toml::table& t, const std::string& what, const std::vector<std::string>& valid) const {
    for (const auto& [k, v] : in_source_order(t))
      if (std::find(valid.begin(), valid.end(), k) == valid.end())
        diag.fail(what, key_region(t, k), what + " unknown key '" + k + "'" + did_you_mean_then(k, valid, "valid keys: " + join(valid)));
  }

  std::vector<std::string> strings(const toml::node& n, const std::string& what) const {
    const toml::array* a = n.as_array();
    if (!a || !a->is_homogeneous(toml::node_type::string) || a->empty())
      diag.fail(what, n.source(), what + ": expected a non-empty array of strings, got " + describe(n));
    std::vector<std::string> out;
    for (const auto& e : *a) out.push_back(e.as_string()->get());
    return out;
  }

  void read_study(const toml::table* t) {
    const Params p = validate_section({"study", t, {"metrics"}, {}}, study_params(), diag);
    const fs::path base(p.string("base"));
    out.base = fs::absolute(base.is_absolute() ? base : fs::absolute(out.file).parent_path() / base).lexically_normal();
    if (!fs::is_regular_file(out.base)) {
      const toml::node* n = t ? t->get("base") : nullptr;
      diag.fail("study.base", n ? n->source() : toml::source_region{},
                "[study] base: no config file " + out.base.string() + " (the path is relative to the study file)");
    }
    out.command = p.string("command");
    const toml::node* command = t ? t->get("command") : nullptr;
    out.command_at = command ? at(command->source()) : OverrideOrigin{file, 0, 0};
    out.combine = p.string("combine");
    out.output_dir = p.string("output_dir");
    out.threads = p.integer("threads");
    out.threads_key = p.string("threads_key");
    if (out.threads_key == kAuto) out.threads_key = auto_threads_key();
    const toml::node* threads_node = t ? t->get("threads") : nullptr;
    if (!threads_node && t) threads_node = t->get("threads_key");
    out.threads_at = threads_node ? at(threads_node->source()) : OverrideOrigin{file, t ? int(t->source().begin.line) : 0,
                                                                                 t ? int(t->source().begin.column) : 0};
    out.metrics = default_metrics(out.command);
    if (const toml::node* m = t ? t->get("metrics") : nullptr) {
      out.metrics = strings(*m, "[study] metrics");
      for (const auto& e : *m->as_array())
        if (auto problem = metric_path_problem(e.as_string()->get()); !problem.empty())
          diag.fail("study.metrics", e.source(), "[study] metrics: " + problem);
        else if (auto missing = metric_schema_problem(out.command, e.as_string()->get()); !missing.empty())
          diag.fail("study.metrics", e.source(), "[study] metrics: " + missing);
    }
  }

  // solver.threads once the solver declares it: harmless where it does not (yet).
  static std::string auto_threads_key() {
    const FrameworkSection* s = run_schema().find("solver");
    return s && s->params().find("threads") ? "solver.threads" : "";
  }

  void read_slurm(const toml::table* t) {
    const Params p = validate_section({"slurm", t, {}, {}}, slurm_params(), diag);
    out.slurm = {p.string("partition"), p.string("account"), p.string("extra"), long(p.integer("runtime_min")),
                 long(p.integer("mem_mb")), p.real("status_checks_per_s")};
  }

  void read_plot(const toml::table* t) {
    out.plot_signals = default_plot_signals();
    if (!t) return;
    only_keys(*t, "[plot]", {"signals"});
    if (const toml::node* s = t->get("signals")) {
      out.plot_signals = strings(*s, "[plot] signals");
      for (const auto& e : *s->as_array())
        if (!is_identifier(e.as_string()->get()))
          diag.fail("plot.signals", e.source(), "[plot] signals: '" + e.as_string()->get() +
                                                    "' is not a column name of history.csv (e.g. fh_min_m)");
    }
  }

  void read_set(const toml::table* t) {
    if (!t) return;
    for (const auto& e : entries(*t, "[set]")) out.fixed.push_back({e.dotted, detail::toml_text(*e.node), at(e.at)});
  }

  void read_axis(const toml::table& t) {
    only_keys(t, "[[axis]]", {"key", "labels", "values"});
    Axis a;
    const toml::node* key = t.get("key");
    if (!key) diag.fail("axis", t.source(), "[[axis]] missing required key 'key' (the config key it varies, e.g. \"grid.nx\")");
    a.key_at = at(key->source());
    if (key->is_string()) a.keys = {key->as_string()->get()};
    else a.keys = strings(*key, "[[axis]] key");
    for (const auto& k : a.keys)
      if (!is_config_key(k))
        diag.fail("axis.key", key->source(),
                  "[[axis]] key: expected SECTION.KEY (a config section and one of its keys, e.g. \"grid.nx\"; "
                  "KIND.MODEL.KEY for one model's parameter), got \"" + k + "\"");
    const toml::node* values = t.get("values");
    const toml::array* va = values ? values->as_array() : nullptr;
    if (!va || va->empty())
      diag.fail("axis.values", values ? values->source() : t.source(),
                "[[axis]] " + a.column() + ": expected `values`, a non-empty array of the values it takes" +
                    (values ? ", got " + describe(*values) : std::string()));
    std::map<std::string, std::size_t> seen;
    match_keys.emplace_back();
    for (const auto& v : *va) {
      if (v.is_table()) diag.fail("axis.values", v.source(), "[[axis]] " + a.column() + " values: expected values, got a table");
      const std::string m = detail::match_key(v);
      if (auto it = seen.find(m); it != seen.end())
        diag.fail("axis.values", v.source(), "[[axis]] " + a.column() + " values: " + detail::toml_text(v) +
                                                 " is given twice (values " + std::to_string(it->second + 1) + " and " +
                                                 std::to_string(a.values.size() + 1) + ")");
      seen.emplace(m, a.values.size());
      a.values.push_back(detail::toml_text(v));
      a.shown.push_back(v.is_string() ? v.as_string()->get() : a.values.back());
      a.labels.push_back(detail::value_label(v));
      a.value_at.push_back(at(v.source()));
      match_keys.back().push_back(m);
    }
    if (const toml::node* labels = t.get("labels")) {
      a.labels = strings(*labels, "[[axis]] labels");
      if (a.labels.size() != a.values.size())
        diag.fail("axis.labels", labels->source(),
                  "[[axis]] " + a.column() + " labels: expected one per value (" + std::to_string(a.values.size()) +
                      "), got " + std::to_string(a.labels.size()));
      for (const auto& e : *labels->as_array())
        if (auto problem = detail::label_problem(e.as_string()->get()); !problem.empty())
          diag.fail("axis.labels", e.source(), "[[axis]] " + a.column() + " labels: " + problem);
    }
    for (std::size_t i = 0; i < a.labels.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (a.labels[i] == a.labels[j])
          diag.fail("axis.labels", t.get("labels") ? t.get("labels")->source() : (*va)[i].source(),
                    "[[axis]] " + a.column() + ": values " + a.values[j] + " and " + a.values[i] +
                        " would share the label '" + a.labels[i] + "' (case folders and legends); give the axis `labels`");
    for (const auto& k : a.keys)
      for (const auto& other : out.axes)
        if (std::find(other.keys.begin(), other.keys.end(), k) != other.keys.end())
          diag.fail("axis.key", key->source(),
                    "[[axis]] key " + k + " is already an axis (" + where_text(other.key_at) + ")");
    out.axes.push_back(std::move(a));
  }

  const Axis* axis_of(const std::string& key) const {
    for (const auto& a : out.axes)
      if (std::find(a.keys.begin(), a.keys.end(), key) != a.keys.end()) return &a;
    return nullptr;
  }

  std::vector<std::string> axis_keys() const {
    std::vector<std::string> keys;
    for (const auto& a : out.axes) keys.insert(keys.end(), a.keys.begin(), a.keys.end());
    return keys;
  }

  void no_axis_conflict(const Setting& s, const std::string& what) const {
    const Axis* a = axis_of(s.key);
    if (!a) return;
    const std::string message = (what.empty() ? "" : what + " ") + s.key + " is an axis of this study (" + where_text(a->key_at) +
                                "): its values come from the axis";
    if (s.origin.file.empty()) throw ConfigError("--set " + s.text() + ": error: " + message, "", 0, 0, s.key);
    diag.fail_at_line(s.key, s.origin.line, s.origin.column, message);
  }

  void expand() {
    if (out.axes.empty()) diag.fail_at_line("axis", 0, 0, "a study needs at least one [[axis]] (key and values)");
    std::vector<std::vector<std::size_t>> combos;
    if (out.combine == "zip") {
      const std::size_t n = out.axes.front().values.size();
      for (const auto& a : out.axes)
        if (a.values.size() != n)
          diag.fail_at_line("axis.values", a.value_at.front().line, a.value_at.front().column,
                            "[[axis]] " + a.column() + ": combine = \"zip\" needs every axis to have as many values as the first (" +
                                std::to_string(n) + "), this one has " + std::to_string(a.values.size()));
      for (std::size_t k = 0; k < n; ++k) combos.emplace_back(out.axes.size(), k);
    } else {
      combos.emplace_back();
      for (const auto& a : out.axes) {
        std::vector<std::vector<std::size_t>> next;
        for (const auto& c : combos)
          for (std::size_t k = 0; k < a.values.size(); ++k) {
            next.push_back(c);
            next.back().push_back(k);
          }
        combos = std::move(next);
      }
    }
    std::map<std::string, std::size_t> ids;
    for (const auto& combo : combos) {
      Case c;
      c.value = combo;
      c.settings = out.fixed;
      for (std::size_t a = 0; a < out.axes.size(); ++a) {
        const Axis& axis = out.axes[a];
        c.id += (a ? "-" : "") + axis.labels[combo[a]];
        for (const auto& k : axis.keys) c.settings.push_back({k, axis.values[combo[a]], axis.value_at[combo[a]]});
      }
      if (auto it = ids.find(c.id); it != ids.end())
        diag.fail_at_line("axis", 0, 0, "cases " + std::to_string(it->second + 1) + " and " + std::to_string(out.cases.size() + 1) +
                                            " would share the folder '" + c.id + "'; give the axes distinct `labels`");
      ids.emplace(c.id, out.cases.size());
      out.cases.push_back(std::move(c));
    }
  }

  void read_case(const toml::table& t) {
    only_keys(t, "[[case]]", {"set", "where"});
    const toml::node* where = t.get("where");
    const toml::node* set = t.get("set");
    if (!where || !set)
      diag.fail("case", t.source(), std::string("[[case]] missing required key '") + (where ? "set" : "where") +
                                        "' (a [[case]] sets `set` in the cases whose axis values match `where`)");
    std::vector<std::pair<std::size_t, std::string>> wanted;  // axis index, match key
    for (const auto& e : entries(table_entry(*where, "[[case]] where"), "[[case]] where")) {
      const Axis* a = axis_of(e.dotted);
      if (!a) {
        const auto keys = axis_keys();
        diag.fail("case.where", e.at, "[[case]] where: " + e.dotted + " is not an axis of this study" +
                                          did_you_mean_then(e.dotted, keys, "axes: " + join(keys)));
      }
      const std::size_t index = std::size_t(a - out.axes.data());
      const std::string m = detail::match_key(*e.node);
      const auto& known = match_keys[index];
      if (std::find(known.begin(), known.end(), m) == known.end())
        diag.fail("case.where", e.node->source(), "[[case]] where: " + e.dotted + " never takes the value " +
                                                      detail::toml_text(*e.node) + "; its values: " + join(a->values));
      wanted.emplace_back(index, m);
    }
    std::vector<Setting> settings;
    for (const auto& e : entries(table_entry(*set, "[[case]] set"), "[[case]] set")) {
      settings.push_back({e.dotted, detail::toml_text(*e.node), at(e.at)});
      no_axis_conflict(settings.back(), "[[case]] set:");
    }
    std::size_t matched = 0;
    for (auto& c : out.cases) {
      bool all = true;
      for (const auto& [axis, m] : wanted) all = all && match_keys[axis][c.value[axis]] == m;
      if (!all) continue;
      ++matched;
      c.settings.insert(c.settings.end(), settings.begin(), settings.end());
    }
    if (!matched) diag.fail("case.where", where->source(), "[[case]] where: no case has all these axis values");
  }

  std::vector<std::vector<std::string>> match_keys;  // per axis, per value
};

}  // namespace

ParamList study_params() {
  ParamList p;
  p.string("base", std::nullopt, "The base config (TOML), relative to the study file; every case is it plus overrides.");
  p.string("command", "steady", "The hdisim command each case runs.").choices(study_commands());
  p.string("combine", "product", "How the axes combine: every combination (product) or their n-th values together (zip).")
      .choices({"product", "zip"});
  p.string("output_dir", "", "Where the cases and results go, relative to the working directory (default out/<study file name>; -o overrides).");
  p.integer("threads", 1, "Cores each case uses: Snakemake's threads of the case job (Slurm --cpus-per-task).").min(1);
  p.string("threads_key", kAuto,
           "Config key set to `threads` in each case (e.g. solver.threads); \"auto\": solver.threads when this hdisim "
           "declares it, \"\": none.");
  return p;
}

ParamList slurm_params() {
  ParamList p;
  p.string("partition", "", "Slurm partition of the case jobs (empty: the cluster's default).");
  p.string("account", "", "Slurm account to charge (empty: the user's default).");
  p.integer("runtime_min", 60, "Wall-time limit of each case job, in minutes.").min(1);
  p.integer("mem_mb", 1000, "Memory of each case job, in MB.").min(1);
  p.string("extra", "", "Further sbatch options for each case job, e.g. \"--qos=short\".");
  p.real("status_checks_per_s", 0.2, "1/s",
         "How often Snakemake asks Slurm about the case jobs (each ask runs sacct or scontrol); a case is seen "
         "finished up to 1/this seconds late (Snakemake allows at most 1).")
      .positive()
      .max(1);
  return p;
}

std::string Axis::column() const { return join(keys, "+"); }

const std::vector<std::string>& study_commands() {
  static const std::vector<std::string> commands = {"steady", "pressure", "run"};
  return commands;
}

std::string result_file(const std::string& command) {
  if (command == "run") return "summary.json";
  return command + ".json";
}

std::vector<std::string> default_metrics(const std::string& command) {
  if (command == "steady") return {"fh_tec_m", "fh_min_m", "pitch_rad", "roll_rad", "air_load_N"};
  if (command == "pressure") return {"load_N", "fh_min_m"};
  return {"signals.fh_min_m.mean", "signals.fh_min_m.peak_to_peak", "signals.down_track_m.peak_to_peak",
          "signals.off_track_m.peak_to_peak", "wall_s"};
}

std::vector<std::string> default_plot_signals() { return {"fh_min_m", "contact_N", "down_track_m", "off_track_m"}; }

std::string metric_path_problem(const std::string& path) {
  // identifier ('.' identifier | '[' digits ']')*
  std::size_t at = identifier_end(path, 0);
  while (at != std::string_view::npos && at < path.size()) {
    if (path[at] == '.') {
      at = identifier_end(path, at + 1);
    } else if (path[at] == '[') {
      std::size_t d = at + 1;
      while (d < path.size() && std::isdigit(static_cast<unsigned char>(path[d]))) ++d;
      at = d > at + 1 && d < path.size() && path[d] == ']' ? d + 1 : std::string_view::npos;
    } else {
      at = std::string_view::npos;
    }
  }
  if (at == path.size()) return "";
  return "'" + path + "' is not a metric path: names joined by '.' with [n] for list entries, e.g. fh_min_m, "
         "signals.off_track_m.peak_to_peak, signals.x_m.peaks[0].f_Hz";
}

Study load_study(const fs::path& file, const std::vector<std::string>& overrides, const fs::path& output_dir) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file.string() + ": error: cannot read the study file", file.string(), 0, 0, "");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string source = file.string();
  const toml::table root = parse_toml(text.str(), source);
  Diagnostics diag(source);
  Reader r{diag, source, {}, {}};
  r.out.file = file;
  for (const auto& [name, node] : in_source_order(root)) {
    if (std::find(kTopLevel.begin(), kTopLevel.end(), name) == kTopLevel.end())
      diag.fail(name, key_region(root, name),
                "unknown section [" + name + "]" + did_you_mean_then(name, kTopLevel, "valid sections of a study: " + join(kTopLevel), "[", "]"));
    const bool array = name == "axis" || name == "case";
    if (!array && !node->is_table()) diag.fail(name, node->source(), "[" + name + "] must be a table, got " + describe(*node));
  }
  r.read_study(root["study"].as_table());
  r.read_slurm(root["slurm"].as_table());
  r.read_plot(root["plot"].as_table());
  r.read_set(root["set"].as_table());
  for (const toml::table* a : r.array_of_tables(root, "axis")) r.read_axis(*a);
  for (const auto& s : r.out.fixed) r.no_axis_conflict(s, "[set]");
  for (const auto& text : overrides) {
    const auto eq = text.find('=');
    if (eq == std::string::npos) throw ConfigError("--set " + text + ": error: expected SECTION.KEY=VALUE", "", 0, 0, "");
    Setting s{trim(text.substr(0, eq)), trim(text.substr(eq + 1)), {}};
    r.no_axis_conflict(s, "");
    r.out.fixed.push_back(std::move(s));
  }
  r.expand();
  for (const toml::table* c : r.array_of_tables(root, "case")) r.read_case(*c);
  if (!output_dir.empty()) r.out.output_dir = output_dir;
  if (r.out.output_dir.empty()) r.out.output_dir = fs::path("out") / file.stem();
  return std::move(r.out);
}

}  // namespace hdisim::study
