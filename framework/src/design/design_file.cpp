// Reading a design file. Its tables are checked like a config's ([design],
// [[variable]], [[objective]], [[constraint]] against ParamLists by the config checker
// itself, with the same messages), then the base config with [set] and every variable
// at its start and bounds, and the ABS keys against the ABS file: all before any solve.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "hdisim/config/diagnostics.hpp"
#include "hdisim/config/section_validator.hpp"
#include "hdisim/config/toml_values.hpp"
#include "hdisim/study/toml_text.hpp"
#include "abs_file.hpp"
#include "hdisim/core/text_file.hpp"
#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/config/schema.hpp"
#include "hdisim/io/output_folder.hpp"
#include "hdisim/design/design.hpp"
#include "hdisim/dynamics/history.hpp"
#include "hdisim/results/run_statistics.hpp"
#include "hdisim/plugin/suggest.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace hdisim::design {

using namespace config_detail;
namespace fs = std::filesystem;

std::string Where::text() const { return file + ":" + std::to_string(line) + ":" + std::to_string(column); }

double Objective::term(double y) const {
  switch (kind) {
    case Kind::minimize: return weight * y / scale;
    case Kind::maximize: return -weight * y / scale;
    case Kind::target: break;
  }
  const double e = (y - target) / scale;
  return weight * e * e;
}

double Constraint::violation(double y) const {
  double v = 0;
  if (lower) v = std::max(v, (*lower - y) / scale);
  if (upper) v = std::max(v, (y - *upper) / scale);
  return v;
}

std::vector<std::string> Design::outputs() const {
  std::vector<std::string> out;
  auto add = [&](const Output& o) {
    if (std::find(out.begin(), out.end(), o.path) == out.end()) out.push_back(o.path);
  };
  for (const auto& o : objectives) add(o.output);
  for (const auto& c : constraints) add(c.output);
  return out;
}

bool Design::needs(const std::string& command) const {
  for (const auto& o : objectives)
    if (o.output.command == command) return true;
  for (const auto& c : constraints)
    if (c.output.command == command) return true;
  return false;
}

namespace {

const std::vector<std::string> kSteady = {"fh_min_m",       "fh_tec_m",        "fh_transducer_m",
                                          "pitch_rad",      "roll_rad",        "air_load_N",
                                          "contact_load_N", "adhesion_load_N", "contact_area_m2",
                                          "max_contact_pressure_Pa", "center_of_pressure_x_m",
                                          "snap_in_margin_m"};
const std::vector<std::string> kPressure = {"load_N", "fh_min_m", "fh_transducer_m", "center_of_pressure_x_m",
                                            "center_of_pressure_y_m"};
const std::vector<std::string> kModeFields = {"frequency_Hz", "damping_ratio", "growth_rate_1_s"};
const std::vector<std::string> kModeBases = {"pitch", "roll", "down_track", "off_track", "yaw"};
const std::vector<std::string> kOrdinals = {"first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth"};
const std::vector<std::string> kAlgorithms = {"direct_l", "direct", "bobyqa", "cobyla", "nelder_mead"};

ParamList design_params() {
  ParamList p;
  p.string("config", std::nullopt, "The base config (TOML), relative to the design file.");
  p.string("algorithm", "bobyqa",
           "NLopt algorithm: direct_l (global, DIRECT-L), direct (global), bobyqa (local, bounds, 2+ variables), "
           "cobyla (local, constraints to NLopt), nelder_mead (local).")
      .choices(kAlgorithms);
  p.integer("max_evaluations", 50, "Evaluation budget (rows of design.csv).").min(1);
  p.real("penalty", 1e3, "1", "Weight of the squared scaled constraint violations added to the merit (not cobyla).")
      .non_negative();
  p.real("x_tolerance", 1e-4, "1", "Stop when a step is below this fraction of every variable's range.").non_negative();
  p.real("initial_step", 0.25, "1", "The local algorithms' first step, as a fraction of each range.").positive().max(1);
  p.boolean("retry_steady", true,
            "A steady solve that fails from [attitude] is tried again from half and twice its fh_m (the first that "
            "converges counts).");
  p.string("output_dir", "", "Result folder, relative to the working directory (default out/<design file name>; -o overrides).");
  return p;
}

ParamList variable_params() {
  ParamList p;
  p.string("name", std::nullopt, "Column name in design.csv (give the unit: preload_N).");
  p.real("lower", std::nullopt, "", "Lower bound.");
  p.real("upper", std::nullopt, "", "Upper bound.");
  return p;
}

ParamList objective_params() {
  ParamList p;
  p.string("output", std::nullopt, "Output path, e.g. steady.fh_min_m.");
  p.real("weight", 1.0, "1", "Weight of the term.").non_negative();
  p.boolean("minimize", false, "Minimise the output (term weight * y / scale).");
  p.boolean("maximize", false, "Maximise the output.");
  return p;
}

ParamList constraint_params() {
  ParamList p;
  p.string("output", std::nullopt, "Output path, e.g. steady.contact_load_N.");
  return p;
}

std::string mode_problem(const std::string& id) {
  // As `hdisim modes` names them: first pitch, second pitch, ...; roll, second roll, ...
  for (const auto& base : kModeBases)
    for (std::size_t k = 0; k < kOrdinals.size(); ++k) {
      const bool bare = base != "pitch" && k == 0;
      if (id == (bare ? base : kOrdinals[k] + "_" + base)) return "";
    }
  return "'" + id + "' is no mode name: a mode is first_pitch, second_pitch, ... or BASE, second_BASE, ... with BASE one of " +
         join({"roll", "down_track", "off_track", "yaw"}) + " (as hdisim modes names them)";
}

struct Reader {
  Diagnostics diag;
  std::string file;
  Design out;

  Where at(const toml::source_region& r) const { return {file, int(r.begin.line), int(r.begin.column)}; }

  void only_keys(const toml::table& t, const std::string& what, const std::vector<std::string>& valid) const {
    for (const auto& [k, v] : in_source_order(t))
      if (std::find(valid.begin(), valid.end(), k) == valid.end())
        diag.fail(what, key_region(t, k),
                  what + " unknown key '" + k + "'" + did_you_mean_then(k, valid, "valid keys: " + join(valid)));
  }

  std::vector<const toml::table*> array_of_tables(const toml::table& root, const std::string& name) const {
    const toml::node* n = root.get(name);
    if (!n) return {};
    const toml::array* a = n->as_array();
    if (!a) diag.fail(name, n->source(), "[" + name + "] must be an array of tables: write each one as [[" + name + "]]");
    std::vector<const toml::table*> out;
    for (const auto& e : *a) {
      if (!e.is_table()) diag.fail(name, e.source(), "[[" + name + "]]: expected a table, got " + describe(e));
      out.push_back(e.as_table());
    }
    return out;
  }

  std::optional<double> number(const toml::table& t, const std::string& key, const std::string& what) const {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    if (const auto v = n->value<double>(); v && (n->is_floating_point() || n->is_integer()) && std::isfinite(*v)) return v;
    diag.fail(what + "." + key, n->source(), what + " " + key + ": expected a finite real, got " + describe(*n));
  }

  Output output(const toml::table& t, const Params& p, const std::string& what) const {
    Output o;
    o.path = p.string("output");
    const toml::source_region r = t.get("output")->source();
    const std::string expected =
        "expected steady.KEY (" + join(kSteady) + "), pressure.KEY (" + join(kPressure) +
        "), modes.MODE.KEY (KEY " + join(kModeFields) + "; MODE e.g. first_pitch, roll, second_pitch), "
        "modes.min_damping_ratio or release.SIGNAL.STATISTIC (SIGNAL a history.csv column, e.g. fh_min_m, "
        "contact_N; STATISTIC " + join(signal_statistic_names()) + ")";
    const auto dot = o.path.find('.');
    if (dot == std::string::npos) diag.fail(what + ".output", r, what + " output '" + o.path + "': " + expected);
    o.command = o.path.substr(0, dot);
    const std::string rest = o.path.substr(dot + 1);
    auto pick = [&](const std::vector<std::string>& keys, const std::string& key, const std::string& in) {
      if (std::find(keys.begin(), keys.end(), key) == keys.end())
        diag.fail(what + ".output", r, what + " output '" + o.path + "': " + in + " has no output '" + key + "'" +
                                           did_you_mean_then(key, keys, "valid: " + join(keys)));
    };
    if (o.command == "steady" || o.command == "pressure") {
      pick(o.command == "steady" ? kSteady : kPressure, rest, o.command);
      o.field = rest;
    } else if (o.command == "modes") {
      if (rest == "min_damping_ratio") {
        o.field = rest;
      } else {
        const auto d2 = rest.find('.');
        if (d2 == std::string::npos) diag.fail(what + ".output", r, what + " output '" + o.path + "': " + expected);
        o.mode = rest.substr(0, d2);
        o.field = rest.substr(d2 + 1);
        if (const auto why = mode_problem(o.mode); !why.empty())
          diag.fail(what + ".output", r, what + " output '" + o.path + "': " + why);
        pick(kModeFields, o.field, "a mode");
      }
    } else if (o.command == "release") {
      // release.SIGNAL.STATISTIC: summary.json's signals of the run (SIGNAL may hold no dot).
      const auto d2 = rest.rfind('.');
      if (d2 == std::string::npos) diag.fail(what + ".output", r, what + " output '" + o.path + "': " + expected);
      pick(history_signals(), rest.substr(0, d2), "release (its signals: history.csv's columns)");
      pick(signal_statistic_names(), rest.substr(d2 + 1), "a release signal");
      o.field = rest;
    } else {
      diag.fail(what + ".output", r,
                what + " output '" + o.path + "': unknown command '" + o.command + "'" +
                    did_you_mean_then(o.command, {"steady", "pressure", "modes", "release"},
                                      "expected one of steady, pressure, modes, release"));
    }
    return o;
  }

  Target target(const std::string& key, const toml::source_region& r) const {
    Target t;
    t.key = key;
    t.at = at(r);
    if (key.rfind("abs.", 0) == 0) {
      t.abs = true;
      if (auto problem = parse_abs_key(key, t); !problem.empty())
        diag.fail("variable.key", r, "[[variable]] key '" + key + "': " + problem);
    } else if (!parse_config_key(key)) {
      diag.fail("variable.key", r,
                "[[variable]] key '" + key + "': expected SECTION.KEY (a config key, e.g. suspension.preload_N; "
                "KIND.MODEL.KEY for one model's parameter) or abs.KEY / abs.region[NAME].KEY[i][j] (a key of the ABS file)");
    }
    return t;
  }

  void read_variable(const toml::table& t) {
    const Params p = validate_section({"[variable]", &t, {"key", "keys", "scale", "offset", "start"}, {}}, variable_params(), diag);
    Variable v;
    v.name = p.string("name");
    v.at = at(t.source());
    v.lower = p.real("lower");
    v.upper = p.real("upper");
    const std::string what = "[[variable]] " + v.name;
    if (!(v.lower < v.upper))
      diag.fail("variable.upper", t.get("upper")->source(),
                what + ": upper (" + toml_number(v.upper) + ") must be greater than lower (" + toml_number(v.lower) + ")");
    for (const auto& other : out.variables)
      if (other.name == v.name) diag.fail("variable.name", t.get("name")->source(), what + ": the name is used twice (" + other.at.text() + ")");
    const toml::node* key = t.get("key");
    const toml::node* keys = t.get("keys");
    if (bool(key) == bool(keys))
      diag.fail("variable.key", (key ? key : keys ? keys : &t)->source(),
                what + ": give either key = \"SECTION.KEY\" or keys = [...] (a linked group), " +
                    std::string(key ? "not both" : "got neither"));
    std::vector<std::pair<std::string, toml::source_region>> names;
    if (key) {
      if (!key->is_string()) diag.fail("variable.key", key->source(), what + " key: expected a string, got " + describe(*key));
      names.push_back({key->as_string()->get(), key->source()});
    } else {
      const toml::array* a = keys->as_array();
      if (!a || a->empty() || !a->is_homogeneous(toml::node_type::string))
        diag.fail("variable.keys", keys->source(), what + " keys: expected a non-empty array of strings, got " + describe(*keys));
      for (const auto& e : *a) names.push_back({e.as_string()->get(), e.source()});
    }
    auto factors = [&](const std::string& k, double def) {
      std::vector<double> f(names.size(), def);
      const toml::node* n = t.get(k);
      if (!n) return f;
      if (n->is_number() && names.size() == 1) {
        f[0] = *n->value<double>();
        return f;
      }
      const toml::array* a = n->as_array();
      if (!a || a->size() != names.size() || !std::all_of(a->begin(), a->end(), [](const toml::node& e) { return e.is_number(); }))
        diag.fail("variable." + k, n->source(),
                  what + " " + k + ": expected " + std::to_string(names.size()) + " real(s), one per key, got " + describe(*n));
      for (std::size_t i = 0; i < names.size(); ++i) f[i] = *(*a)[i].value<double>();
      return f;
    };
    const auto scale = factors("scale", 1.0), offset = factors("offset", 0.0);
    for (std::size_t i = 0; i < names.size(); ++i) {
      Target tg = target(names[i].first, names[i].second);
      tg.scale = scale[i];
      tg.offset = offset[i];
      for (const auto& other : out.variables)
        for (const auto& ot : other.targets)
          if (ot.key == tg.key)
            diag.fail("variable.key", names[i].second, what + ": key " + tg.key + " is already set by variable " + other.name + " (" + other.at.text() + ")");
      v.targets.push_back(tg);
    }
    if (const auto s = number(t, "start", "[[variable]]")) {
      if (*s < v.lower || *s > v.upper)
        diag.fail("variable.start", t.get("start")->source(),
                  what + " start " + toml_number(*s) + " is outside [lower, upper] = [" + toml_number(v.lower) + ", " +
                      toml_number(v.upper) + "]");
      v.start = *s;
    } else {
      v.start = std::nan("");  // the base's value, or the middle (resolved with the config)
    }
    out.variables.push_back(std::move(v));
  }

  void read_objective(const toml::table& t) {
    const Params p = validate_section({"[objective]", &t, {"target", "scale"}, {}}, objective_params(), diag);
    Objective o;
    o.at = at(t.source());
    o.output = output(t, p, "[[objective]]");
    o.weight = p.real("weight");
    const auto target = number(t, "target", "[[objective]]");
    const int kinds = int(bool(target)) + int(p.boolean("minimize")) + int(p.boolean("maximize"));
    if (kinds != 1)
      diag.fail("objective", t.source(),
                "[[objective]] " + o.output.path + ": give exactly one of target = VALUE, minimize = true, maximize = true" +
                    (kinds ? " (got " + std::to_string(kinds) + ")" : std::string()));
    if (target) {
      o.kind = Objective::Kind::target;
      o.target = *target;
    } else {
      o.kind = p.boolean("minimize") ? Objective::Kind::minimize : Objective::Kind::maximize;
    }
    o.scale = target && *target != 0 ? std::abs(*target) : 1.0;
    if (const auto s = number(t, "scale", "[[objective]]")) {
      if (*s <= 0) diag.fail("objective.scale", t.get("scale")->source(), "[[objective]] scale: expected a real > 0, got " + toml_number(*s));
      o.scale = *s;
    }
    out.objectives.push_back(o);
  }

  void read_constraint(const toml::table& t) {
    const Params p = validate_section({"[constraint]", &t, {"lower", "upper", "scale"}, {}}, constraint_params(), diag);
    Constraint c;
    c.at = at(t.source());
    c.output = output(t, p, "[[constraint]]");
    c.lower = number(t, "lower", "[[constraint]]");
    c.upper = number(t, "upper", "[[constraint]]");
    const std::string what = "[[constraint]] " + c.output.path;
    if (!c.lower && !c.upper) diag.fail("constraint", t.source(), what + ": give lower, upper or both");
    if (c.lower && c.upper && !(*c.lower < *c.upper))
      diag.fail("constraint.upper", t.get("upper")->source(),
                what + ": upper (" + toml_number(*c.upper) + ") must be greater than lower (" + toml_number(*c.lower) + ")");
    const double span = c.lower && c.upper ? *c.upper - *c.lower : std::abs(c.lower ? *c.lower : *c.upper);
    c.scale = span > 0 ? span : 1.0;
    if (const auto s = number(t, "scale", "[[constraint]]")) {
      if (*s <= 0) diag.fail("constraint.scale", t.get("scale")->source(), "[[constraint]] scale: expected a real > 0, got " + toml_number(*s));
      c.scale = *s;
    }
    out.constraints.push_back(c);
  }

  void read_set(const toml::table& t, const std::string& prefix) {
    for (const auto& [k, v] : in_source_order(t)) {
      const std::string dotted = prefix + k;
      if (const toml::table* sub = v->as_table()) {
        read_set(*sub, dotted + ".");
      } else if (parse_config_key(dotted)) {
        out.fixed.push_back(dotted + "=" + study::detail::toml_text(*v));
        out.fixed_at.push_back({file, int(key_region(t, k).begin.line), int(key_region(t, k).begin.column)});
      } else {
        diag.fail("set", key_region(t, k), "[set] '" + dotted + "': expected SECTION.KEY = value (a config key)");
      }
    }
  }
};

// The config with [set] and the variables at x, each override at the line that wrote it.
RunConfig load_at(const Design& d, PluginRegistry& registry, const std::vector<double>& x, const fs::path& scratch,
                  const std::vector<std::string>& extra = {}) {
  std::vector<std::string> sets = d.fixed;
  std::vector<OverrideOrigin> origins = d.fixed_at;
  for (const auto& e : extra) {
    sets.push_back(e);
    origins.push_back({});
  }
  const std::string abs = write_abs_at(d, x, scratch);
  if (!abs.empty()) {
    sets.push_back("slider.abs=" + abs);
    origins.push_back({d.file.string(), 0, 0});
  }
  for (std::size_t i = 0; i < d.variables.size(); ++i)
    for (const auto& t : d.variables[i].targets)
      if (!t.abs) {
        sets.push_back(t.key + "=" + toml_number(t.scale * x[i] + t.offset));
        origins.push_back({t.at.file, t.at.line, t.at.column});
      }
  return load_config(run_schema(), d.config, sets, registry, origins);
}

std::optional<double> config_value(const RunConfig& c, const std::string& key) {
  const auto k = parse_config_key(key);
  if (!k) return std::nullopt;
  const Params* p = nullptr;
  if (auto s = c.sections.find(k->section); s != c.sections.end() && k->model.empty()) p = &s->second;
  if (const PluginChoice* pc = c.plugin(k->section); pc && (k->model.empty() || k->model == pc->name)) p = &pc->params;
  if (!p || !p->has(k->key)) return std::nullopt;
  try {
    return p->real(k->key);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

std::vector<std::string> design_outputs() {
  std::vector<std::string> out;
  for (const auto& k : kSteady) out.push_back("steady." + k);
  for (const auto& k : kPressure) out.push_back("pressure." + k);
  for (const auto& k : kModeFields) out.push_back("modes.MODE." + k);
  out.push_back("modes.min_damping_ratio");
  for (const auto& k : signal_statistic_names()) out.push_back("release.SIGNAL." + k);
  return out;
}

Design load_design(const fs::path& file, PluginRegistry& registry, const std::string& output_dir) {
  const std::string name = file.string();
  const TextFile f = read_text_file(file);
  if (!f.ok()) throw ConfigError(name + ": error: cannot read the design file: " + f.error, name, 0, 0, "");
  const std::string& text = f.text;
  toml::table root = parse_toml(text, name);
  Reader r{Diagnostics(name), name, {}};
  r.out.file = fs::absolute(file);
  r.only_keys(root, "design file:", {"constraint", "design", "objective", "set", "variable"});
  const toml::node* dn = root.get("design");
  if (dn && !dn->is_table()) r.diag.fail("design", dn->source(), "[design] must be a table");
  const toml::table* dt = dn ? dn->as_table() : nullptr;
  const Params p = validate_section({"design", dt, {}, {}}, design_params(), r.diag);
  const fs::path base(p.string("config"));
  r.out.config = (base.is_absolute() ? base : r.out.file.parent_path() / base).lexically_normal();
  if (!fs::is_regular_file(r.out.config))
    r.diag.fail("design.config", dt->get("config")->source(),
                "[design] config: no config file " + r.out.config.string() + " (the path is relative to the design file)");
  r.out.algorithm = p.string("algorithm");
  r.out.max_evaluations = int(p.integer("max_evaluations"));
  r.out.penalty = p.real("penalty");
  r.out.x_tolerance = p.real("x_tolerance");
  r.out.initial_step = p.real("initial_step");
  r.out.retry_steady = p.boolean("retry_steady");
  r.out.output_dir = !output_dir.empty()          ? fs::path(output_dir)
                     : !p.string("output_dir").empty() ? fs::path(p.string("output_dir"))
                                                       : fs::path("out") / file.stem();
  if (const std::string problem = io::not_a_folder_problem(r.out.output_dir); !problem.empty()) {
    if (!output_dir.empty()) throw ConfigError("-o " + output_dir + ": error: " + problem, name, 0, 0, "");
    if (!p.string("output_dir").empty())
      r.diag.fail("design.output_dir", dt->get("output_dir")->source(), "[design] output_dir: " + problem);
    throw ConfigError(name + ": error: " + problem + " (-o DIR writes elsewhere)", name, 0, 0, "");
  }
  if (const toml::node* s = root.get("set")) {
    if (!s->is_table()) r.diag.fail("set", s->source(), "[set] must be a table of SECTION.KEY = value");
    r.read_set(*s->as_table(), "");
  }
  for (const toml::table* t : r.array_of_tables(root, "variable")) r.read_variable(*t);
  for (const toml::table* t : r.array_of_tables(root, "objective")) r.read_objective(*t);
  for (const toml::table* t : r.array_of_tables(root, "constraint")) r.read_constraint(*t);
  if (r.out.variables.empty()) r.diag.fail_at_line("variable", 0, 0, "a design needs at least one [[variable]] (key, lower, upper)");
  if (r.out.objectives.empty()) r.diag.fail_at_line("objective", 0, 0, "a design needs at least one [[objective]] (output and target, minimize or maximize)");
  if (r.out.algorithm == "bobyqa" && r.out.variables.size() < 2) {
    const toml::node* a = dt->get("algorithm");
    r.diag.fail("design.algorithm", a ? a->source() : dt->source(),
                "[design] algorithm: bobyqa needs at least 2 variables (Powell's method); with one use cobyla or direct_l");
  }

  // The base config with [set] alone: the ABS file, the variables' base values.
  Design& d = r.out;
  const RunConfig plain = load_config(run_schema(), d.config, d.fixed, registry, d.fixed_at);
  const std::string abs = plain.section("slider").string("abs");
  if (!abs.empty()) d.abs_file = plain.resolve(abs);
  d.plots = plain.section("output").boolean("plots");
  for (auto& v : d.variables) {
    for (const auto& t : v.targets) {
      if (t.abs && d.abs_file.empty())
        r.diag.fail_at_line("variable.key", t.at.line, t.at.column,
                            "[[variable]] " + v.name + " key " + t.key + ": the base config has no ABS file ([slider] abs)");
      if (t.abs)
        if (auto why = abs_key_problem(d.abs_file, t); !why.empty())
          r.diag.fail_at_line("variable.key", t.at.line, t.at.column, "[[variable]] " + v.name + " key " + t.key + ": " + why);
    }
    if (std::isnan(v.start)) {
      const Target& t = v.targets.front();
      std::optional<double> b = t.abs ? abs_value(d.abs_file, t) : config_value(plain, t.key);
      if (b && t.scale != 0) b = (*b - t.offset) / t.scale;
      v.start = b && *b >= v.lower && *b <= v.upper ? *b : 0.5 * (v.lower + v.upper);
    }
  }
  // The checks' scratch folder goes when they end, passed or refused (a refusal once
  // left it behind, out/check).
  const fs::path scratch = d.output_dir / "check";
  struct RemoveScratch {
    fs::path dir;
    ~RemoveScratch() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } remove_scratch{scratch};
  fs::create_directories(scratch);
  // Every variable at its bounds and start, the others at their starts.
  std::vector<double> x0;
  for (const auto& v : d.variables) x0.push_back(v.start);
  check_case(load_at(d, registry, x0, scratch), registry);
  for (std::size_t i = 0; i < d.variables.size(); ++i)
    for (double b : {d.variables[i].lower, d.variables[i].upper}) {
      std::vector<double> x = x0;
      x[i] = b;
      try {
        check_case(load_at(d, registry, x, scratch), registry);
      } catch (const ConfigError& e) {
        throw ConfigError(d.variables[i].at.text() + ": error: [[variable]] " + d.variables[i].name + " at " +
                              toml_number(b) + ": " + e.what(),
                          name, d.variables[i].at.line, d.variables[i].at.column, "variable." + d.variables[i].name);
      }
    }
  return d;
}

RunConfig config_at(const Design& d, PluginRegistry& registry, const std::vector<double>& x, const fs::path& scratch,
                    const std::vector<std::string>& extra) {
  return load_at(d, registry, x, scratch, extra);
}

}  // namespace hdisim::design
