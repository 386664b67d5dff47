// The optimisation loop on NLopt's C interface: the variables scaled to [0, 1], one
// evaluation per objective call (COBYLA's constraint calls at the same point reuse it),
// every evaluation a row of design.csv as soon as it is done. --resume replays the rows
// to the algorithm, which asks for the same points again (every algorithm here is
// deterministic), then goes on from the first point not in the file.
#include <nlopt.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <ostream>
#include <sstream>

#include "hdisim/config/diagnostics.hpp"
#include "hdisim/config/overrides.hpp"
#include "abs_file.hpp"
#include "hdisim/core/text_file.hpp"
#include "hdisim/design/design.hpp"
#include "hdisim/io/json.hpp"
#include "hdisim/io/plot.hpp"
#include "hdisim/plugin/suggest.hpp"
#include "hdisim/io/output_folder.hpp"

namespace hdisim::design {

namespace fs = std::filesystem;

namespace {

// What a failed evaluation scores. DIRECT and Nelder-Mead only compare merits, so it is
// a value above any a design reaches: at 10 x the largest merit before it, a failure
// early in a search (the box's centre is DIRECT's first point) scored below the
// designs found later, and DIRECT-L then refined the box around it (measured: 263 of
// 613 evaluations within 1e-5 of each range from a failed centre). BOBYQA and COBYLA
// fit models to the values, which one huge value would wreck: there it stays 10 x the
// largest.
double failed_merit(const std::string& algorithm, double largest_merit) {
  if (algorithm == "direct" || algorithm == "direct_l" || algorithm == "nelder_mead") return 1e30;
  return 10 * largest_merit;
}

std::string csv_field(const std::string& s) {
  std::string flat = s;
  for (char& c : flat)
    if (c == '\n' || c == '\r') c = ' ';
  if (flat.find_first_of(",\"") == std::string::npos) return flat;
  std::string q = "\"";
  for (char c : flat) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::vector<std::string> csv_split(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

std::string number(double v) {
  if (std::isnan(v)) return "nan";
  return toml_number(v);
}

double parse_number(const std::string& s) {
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  std::size_t used = 0;
  const double v = std::stod(s, &used);
  if (used != s.size()) throw std::invalid_argument(s);
  return v;
}

std::vector<std::string> header(const Design& d) {
  std::vector<std::string> h{"evaluation_1"};
  for (const auto& v : d.variables) h.push_back(v.name);
  for (const auto& o : d.outputs()) h.push_back(o);
  h.push_back("objective_1");
  for (const auto& c : d.constraints) h.push_back(c.output.path + ".violation_1");
  for (const auto& s : {"violation_1", "merit_1", "feasible_1", "wall_s", "status", "cause"}) h.push_back(s);
  return h;
}

struct Loop;

struct ConstraintCall {
  Loop* loop;
  std::size_t j;
  bool lower;
};

struct Loop {
  const Design& d;
  PluginRegistry& registry;
  const RunOptions& options;
  std::ostream& out;
  fs::path csv_path, scratch;
  std::vector<Evaluation> replay;
  std::size_t replayed = 0;
  std::vector<Evaluation> evals;
  int best = -1;
  double largest_merit = 1;  // |merit| of the evaluations that ran (failed_merit)
  nlopt_opt opt = nullptr;
  std::exception_ptr error;
  bool budget_spent = false;

  std::vector<double> to_x(const double* u) const {
    std::vector<double> x(d.variables.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto& v = d.variables[i];
      x[i] = std::min(v.upper, std::max(v.lower, v.lower + u[i] * (v.upper - v.lower)));
    }
    return x;
  }

  bool better(const Evaluation& a, const Evaluation& b) const {
    if (a.feasible() != b.feasible()) return a.feasible();
    if (a.ok != b.ok) return a.ok;
    return a.feasible() ? a.objective < b.objective : a.merit < b.merit;
  }

  void append(const Evaluation& e) {
    std::ofstream f(csv_path, std::ios::app);
    std::vector<std::string> row{std::to_string(evals.size() + 1)};
    for (double x : e.x) row.push_back(number(x));
    for (double y : e.outputs) row.push_back(number(y));
    row.push_back(e.ok ? number(e.objective) : "nan");
    for (double v : e.violations) row.push_back(e.ok ? number(v) : "nan");
    row.push_back(e.ok ? number(e.violation) : "nan");
    row.push_back(number(e.merit));
    row.push_back(e.feasible() ? "1" : "0");
    row.push_back(number(e.wall_s));
    row.push_back(e.ok ? "ok" : "failed");
    row.push_back(csv_field(e.cause));
    f << join(row, ",") << "\n";
    f.flush();
    if (!f) throw std::runtime_error("cannot write " + csv_path.string());
  }

  void progress(const Evaluation& e, bool from_file) {
    char line[512];
    const Evaluation* b = best >= 0 ? &evals[std::size_t(best)] : nullptr;
    std::snprintf(line, sizeof line, "[%d/%d] %s merit %.6g%s%s, %.2f s | best #%d merit %.6g%s\n", int(evals.size()),
                  d.max_evaluations, e.ok ? "ok    " : "FAILED", e.merit,
                  e.ok && !e.feasible() ? " (infeasible)" : "", from_file ? " (from design.csv)" : "", e.wall_s,
                  best + 1, b ? b->merit : 0.0, b && !b->feasible() ? " (infeasible)" : "");
    out << line;
    if (!e.ok) out << "  cause: " << e.cause << "\n";
    out.flush();
  }

  // The evaluation at u: the last one when u is its point (COBYLA asks for the
  // objective and each constraint separately), else the next row of design.csv or a new one.
  const Evaluation* at(const double* u) {
    const std::vector<double> x = to_x(u);
    if (!evals.empty() && evals.back().x == x) return &evals.back();
    if (int(evals.size()) >= d.max_evaluations) {
      budget_spent = true;
      nlopt_force_stop(opt);
      return nullptr;
    }
    Evaluation e;
    const bool from_file = replayed < replay.size();
    if (from_file) {
      e = replay[replayed++];
      if (e.x != x) {
        std::string want, got;
        for (std::size_t i = 0; i < x.size(); ++i) {
          want += (i ? ", " : "") + number(x[i]);
          got += (i ? ", " : "") + number(e.x[i]);
        }
        throw std::runtime_error(csv_path.string() + " row " + std::to_string(replayed) + " is at (" + got +
                                 ") but the algorithm now asks for (" + want +
                                 "): the file is from another design or algorithm. Remove it (or use another -o) to "
                                 "start again");
      }
    } else {
      e = evaluate(d, registry, x, scratch, options.cores);
    }
    if (e.ok) {
      double penalty = 0;
      if (d.algorithm != "cobyla")
        for (double v : e.violations) penalty += v * v;
      e.merit = e.objective + d.penalty * penalty;
    } else {
      e.merit = failed_merit(d.algorithm, largest_merit);
    }
    if (e.ok && std::isfinite(e.merit)) largest_merit = std::max(largest_merit, std::abs(e.merit));
    if (!from_file) append(e);
    evals.push_back(std::move(e));
    if (best < 0 || better(evals.back(), evals[std::size_t(best)])) best = int(evals.size()) - 1;
    progress(evals.back(), from_file);
    return &evals.back();
  }

  static double objective(unsigned, const double* u, double*, void* data) {
    auto* loop = static_cast<Loop*>(data);
    try {
      const Evaluation* e = loop->at(u);
      return e ? e->merit : loop->evals.back().merit;
    } catch (...) {
      loop->error = std::current_exception();
      nlopt_force_stop(loop->opt);
      return 0;
    }
  }

  static double constraint(unsigned, const double* u, double*, void* data) {
    auto* c = static_cast<ConstraintCall*>(data);
    Loop* loop = c->loop;
    try {
      const Evaluation* e = loop->at(u);
      if (!e || !e->ok) return 1.0;  // a failed evaluation: one scale past the bound
      const Constraint& k = loop->d.constraints[c->j];
      const std::vector<std::string> names = loop->d.outputs();
      const double y = e->outputs[std::size_t(std::find(names.begin(), names.end(), k.output.path) - names.begin())];
      return c->lower ? (*k.lower - y) / k.scale : (y - *k.upper) / k.scale;
    } catch (...) {
      loop->error = std::current_exception();
      nlopt_force_stop(loop->opt);
      return 0;
    }
  }
};

std::vector<Evaluation> read_rows(const Design& d, const fs::path& csv) {
  const TextFile f = read_text_file(csv);
  if (!f.ok()) throw std::runtime_error("--resume: cannot read " + csv.string() + ": " + f.error);
  // An interrupted write leaves a last line without its newline: not a row.
  const std::string text = f.text.substr(0, f.text.rfind('\n') == std::string::npos ? 0 : f.text.rfind('\n') + 1);
  if (text.size() != f.text.size()) std::ofstream(csv, std::ios::trunc) << text;
  std::istringstream in(text);
  std::string line;
  const std::vector<std::string> want = header(d);
  if (!std::getline(in, line) || csv_split(line) != want)
    throw std::runtime_error("--resume: " + csv.string() + " has other columns than this design file writes (" +
                             join(want) + "): it is from another design. Remove it (or use another -o) to start again");
  std::vector<Evaluation> rows;
  const std::size_t nv = d.variables.size(), no = d.outputs().size();
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    const auto cells = csv_split(line);
    try {
      if (cells.size() != want.size()) throw std::invalid_argument("columns");
      Evaluation e;
      for (std::size_t i = 0; i < nv; ++i) e.x.push_back(parse_number(cells[1 + i]));
      for (std::size_t i = 0; i < no; ++i) e.outputs.push_back(parse_number(cells[1 + nv + i]));
      e.wall_s = parse_number(cells[want.size() - 3]);
      e.ok = cells[want.size() - 2] == "ok";
      e.cause = cells.back();
      score(d, e);
      rows.push_back(std::move(e));
    } catch (const std::exception&) {
      throw std::runtime_error("--resume: " + csv.string() + ":" + std::to_string(n) + ": not a row of this design (" +
                               std::to_string(want.size()) + " columns)");
    }
  }
  return rows;
}

// Relative file paths of the base config (the ABS, a contact or disk table) as seen
// from `dir`, where the best config is written.
void repoint_paths(toml::node& n, const fs::path& from, const fs::path& dir) {
  if (auto* t = n.as_table()) {
    for (auto&& [k, v] : *t) repoint_paths(v, from, dir);
  } else if (auto* a = n.as_array()) {
    for (auto& v : *a) repoint_paths(v, from, dir);
  } else if (auto* s = n.as_string()) {
    const fs::path p(s->get());
    std::error_code ec;
    if (!s->get().empty() && p.is_relative() && fs::is_regular_file(from / p, ec))
      *s = fs::relative(fs::absolute(from / p), fs::absolute(dir)).generic_string();
  }
}

void write_best(const Design& d, const Evaluation& best, int index, const fs::path& dir) {
  const TextFile f = read_text_file(d.config);
  if (!f.ok()) throw std::runtime_error("cannot read " + d.config.string() + ": " + f.error);
  toml::table root = config_detail::parse_toml(f.text, d.config.string());
  config_detail::Diagnostics diag(d.file.string());
  // [set]'s paths are relative to the base config's folder, as the config's own are:
  // both move to the output folder's point of view together.
  config_detail::apply_overrides(root, d.fixed, diag);
  repoint_paths(root, d.config.parent_path(), dir);
  std::vector<std::string> sets;
  bool abs = false;
  for (std::size_t i = 0; i < d.variables.size(); ++i)
    for (const auto& t : d.variables[i].targets) {
      if (t.abs) abs = true;
      else sets.push_back(t.key + "=" + toml_number(t.scale * best.x[i] + t.offset));
    }
  if (abs) {
    std::ofstream(dir / "best_abs.toml") << abs_text_at(d, best.x);
    sets.push_back("slider.abs=\"best_abs.toml\"");
  }
  config_detail::apply_overrides(root, sets, diag);
  std::ostringstream s;
  s << "# The best design of hdisim design " << d.file.filename().string() << " (evaluation " << index + 1
    << " of design.csv, merit " << number(best.merit) << "):\n# " << d.config.filename().string() << " with\n";
  for (const auto& o : d.fixed) s << "#   --set " << o << "\n";
  for (const auto& o : sets) s << "#   --set " << o << "\n";
  s << root << "\n";
  std::ofstream(dir / "best_config.toml") << s.str();
}

const char* nlopt_reason(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS: return "success";
    case NLOPT_STOPVAL_REACHED: return "stopval reached";
    case NLOPT_FTOL_REACHED: return "objective tolerance reached";
    case NLOPT_XTOL_REACHED: return "x_tolerance reached";
    case NLOPT_MAXEVAL_REACHED: return "max_evaluations reached";
    case NLOPT_MAXTIME_REACHED: return "time limit reached";
    case NLOPT_FORCED_STOP: return "max_evaluations reached";
    case NLOPT_ROUNDOFF_LIMITED: return "round-off limited";
    case NLOPT_OUT_OF_MEMORY: return "out of memory";
    case NLOPT_INVALID_ARGS: return "invalid arguments";
    default: return "failure";
  }
}

nlopt_algorithm algorithm(const std::string& name) {
  if (name == "direct_l") return NLOPT_GN_DIRECT_L;
  if (name == "direct") return NLOPT_GN_DIRECT;
  if (name == "cobyla") return NLOPT_LN_COBYLA;
  if (name == "nelder_mead") return NLOPT_LN_NELDERMEAD;
  return NLOPT_LN_BOBYQA;
}

}  // namespace

Outcome run_design(const Design& d, PluginRegistry& registry, const RunOptions& options, std::ostream& out) {
  const fs::path dir = d.output_dir;
  if (const std::string problem = io::create_output_folder(dir); !problem.empty()) throw std::runtime_error(problem);
  Loop loop{d, registry, options, out, dir / "design.csv", dir / "evaluation", {}, 0, {}, -1, 1, nullptr, nullptr, false};
  if (options.resume && fs::exists(loop.csv_path)) {
    loop.replay = read_rows(d, loop.csv_path);
  } else {
    if (fs::exists(loop.csv_path) && !options.resume)
      throw std::runtime_error(loop.csv_path.string() + " exists: --resume continues it; remove it (or use another -o) "
                               "to start again");
    std::ofstream(loop.csv_path) << join(header(d), ",") << "\n";
  }
  const auto t0 = std::chrono::steady_clock::now();
  const unsigned n = unsigned(d.variables.size());
  loop.opt = nlopt_create(algorithm(d.algorithm), n);
  std::vector<double> u(n), lo(n, 0.0), hi(n, 1.0);
  for (unsigned i = 0; i < n; ++i) {
    const auto& v = d.variables[i];
    u[i] = (v.start - v.lower) / (v.upper - v.lower);
  }
  nlopt_set_lower_bounds(loop.opt, lo.data());
  nlopt_set_upper_bounds(loop.opt, hi.data());
  nlopt_set_min_objective(loop.opt, &Loop::objective, &loop);
  std::vector<ConstraintCall> calls;
  calls.reserve(2 * d.constraints.size());
  if (d.algorithm == "cobyla")
    for (std::size_t j = 0; j < d.constraints.size(); ++j) {
      if (d.constraints[j].lower) calls.push_back({&loop, j, true});
      if (d.constraints[j].upper) calls.push_back({&loop, j, false});
    }
  for (auto& c : calls) nlopt_add_inequality_constraint(loop.opt, &Loop::constraint, &c, 0.0);
  nlopt_set_maxeval(loop.opt, d.max_evaluations);
  nlopt_set_xtol_abs1(loop.opt, d.x_tolerance);
  nlopt_set_initial_step1(loop.opt, d.initial_step);
  out << "hdisim design " << d.file.filename().string() << ": " << n << " variable(s), " << d.objectives.size()
      << " objective(s), " << d.constraints.size() << " constraint(s), " << d.algorithm << ", at most "
      << d.max_evaluations << " evaluations" << (loop.replay.empty() ? "" : ", " + std::to_string(loop.replay.size()) + " of them in design.csv")
      << "\n";
  double minf = 0;
  const nlopt_result r = nlopt_optimize(loop.opt, u.data(), &minf);
  nlopt_destroy(loop.opt);
  if (loop.error) std::rethrow_exception(loop.error);
  fs::remove_all(loop.scratch);

  Outcome o;
  o.evaluations = loop.evals;
  o.best = loop.best;
  o.replayed = int(loop.replayed);
  o.stop = loop.budget_spent ? "max_evaluations reached" : nlopt_reason(r);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // convergence.csv/.png: each evaluation's merit and the best so far.
  {
    std::ofstream c(dir / "convergence.csv");
    c << "evaluation_1,merit_1,best_merit_1";
    for (const auto& v : d.variables) c << "," << v.name;
    c << "\n";
    double best_so_far = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < o.evaluations.size(); ++k) {
      const auto& e = o.evaluations[k];
      if (e.ok) best_so_far = std::min(best_so_far, e.merit);
      c << k + 1 << "," << number(e.merit) << "," << number(std::isfinite(best_so_far) ? best_so_far : e.merit);
      for (double x : e.x) c << "," << number(x);
      c << "\n";
    }
  }
  const bool plots = options.plots && d.plots;
  if (plots && !o.evaluations.empty()) {
    std::vector<std::string> ys{"merit_1", "best_merit_1"};
    for (const auto& v : d.variables) ys.push_back(v.name);
    io::plot_lines(dir / "convergence.csv", "evaluation_1", ys, dir / "convergence.png",
                   "hdisim design " + d.file.filename().string() + " (" + d.algorithm + ")");
  }

  io::Json summary;
  summary.set("design", d.file.string())
      .set("config", d.config.string())
      .set("algorithm", d.algorithm)
      .set("evaluations", int(o.evaluations.size()))
      .set("from_design_csv", o.replayed)
      .set("stop", o.stop)
      .set("wall_s", wall);
  int failed = 0, feasible = 0;
  for (const auto& e : o.evaluations) {
    failed += !e.ok;
    feasible += e.feasible();
  }
  summary.set("failed", failed).set("feasible", feasible);
  char line[512];
  std::snprintf(line, sizeof line, "%d evaluations (%d from design.csv, %d failed, %d feasible), %s, %.1f s\n",
                int(o.evaluations.size()), o.replayed, failed, feasible, o.stop.c_str(), wall);
  out << line;
  if (o.best >= 0) {
    const Evaluation& b = o.evaluations[std::size_t(o.best)];
    write_best(d, b, o.best, dir);
    io::Json vars, outs, viol;
    std::snprintf(line, sizeof line, "best: evaluation %d, merit %.6g, objective %.6g, %s\n", o.best + 1, b.merit,
                  b.objective, b.feasible() ? "feasible" : b.ok ? "INFEASIBLE (constraints violated)" : "FAILED");
    out << line;
    for (std::size_t i = 0; i < d.variables.size(); ++i) {
      vars.set(d.variables[i].name, b.x[i]);
      std::snprintf(line, sizeof line, "  %s = %.6g\n", d.variables[i].name.c_str(), b.x[i]);
      out << line;
    }
    // A failed best (every evaluation failed) has no outputs: null, not NaN.
    auto value = [](double v) { return std::isfinite(v) ? io::Json(v) : io::Json(nullptr); };
    const auto names = d.outputs();
    for (std::size_t k = 0; k < names.size(); ++k) {
      outs.set(names[k], value(b.outputs[k]));
      std::snprintf(line, sizeof line, "  %s = %.6g\n", names[k].c_str(), b.outputs[k]);
      out << line;
    }
    for (std::size_t j = 0; j < d.constraints.size(); ++j)
      viol.set(d.constraints[j].output.path, j < b.violations.size() ? value(b.violations[j]) : io::Json(nullptr));
    summary.set("best", io::Json()
                            .set("evaluation", o.best + 1)
                            .set("merit", value(b.merit))
                            .set("objective", value(b.objective))
                            .set("violation", value(b.violation))
                            .set("feasible", b.feasible())
                            .set("variables", vars)
                            .set("outputs", outs)
                            .set("violations", viol)
                            .set("config", "best_config.toml"));
  }
  summary.write(dir / "summary.json");
  out << "wrote " << (dir / "design.csv").string() << ", convergence.csv" << (plots ? "/.png" : "")
      << ", summary.json" << (o.best >= 0 ? ", best_config.toml" : "") << "\n";
  return o;
}

void require_feasible(const Outcome& r) {
  if (r.best < 0 || !r.evaluations[std::size_t(r.best)].feasible())
    throw std::runtime_error("no feasible design among the " + std::to_string(r.evaluations.size()) + " evaluations" +
                             (r.best >= 0 ? "; the least infeasible is in best_config.toml and summary.json" : ""));
}

}  // namespace hdisim::design
