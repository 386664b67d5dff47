// BearingSolver: grid sequencing over Levels, Newton on each, outputs and load
// sensitivities on the finest (docs/reynolds.md).
#include "hdisim/reynolds/bearing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "discretisation.hpp"
#include "film_response_impl.hpp"
#include "linear_solver.hpp"
#include "newton.hpp"
#include "outputs.hpp"
#include "parallel.hpp"

namespace hdisim {

using namespace reynolds;

const ParamTable<ReynoldsOptions>& ReynoldsOptions::table() {
  static const ParamTable<ReynoldsOptions> table = [] {
    ParamTable<ReynoldsOptions> t;
    t.real("tolerance", &ReynoldsOptions::tolerance, "1",
           "Newton stops when max_k |R_k| / sum_j |J_kj| (a Jacobi estimate of the largest nodal "
           "pressure correction, in units of the ambient pressure) falls below this.")
        .positive()
        .max(1e-2);
    t.integer("max_iterations", &ReynoldsOptions::max_iterations,
              "Newton iterations per grid level before the solve is declared failed.")
        .min(1);
    t.boolean("verbose", &ReynoldsOptions::verbose,
              "Print one line per Newton iteration (residual, step, linear iterations) to stderr.");
    t.string("linear_solver", &ReynoldsOptions::linear_solver,
             "Linear solver of the Newton steps: multigrid (FGMRES with an aggregation multigrid "
             "K-cycle, cost linear in the grid size), direct (UMFPACK LU), or auto (multigrid, "
             "falling back to LU for a Jacobian on which it stalls).")
        .choices({"auto", "multigrid", "direct"});
    t.boolean("grid_sequencing", &ReynoldsOptions::grid_sequencing,
              "Solves without an initial pressure start on every second node of the grid, "
              "repeatedly, and interpolate each solution to the next finer grid.");
    t.integer("coarsest_nodes", &ReynoldsOptions::coarsest_nodes,
              "Grid sequencing stops before a level with fewer nodes than this in x or y.")
        .min(5);
    t.real("spacing_floor_m", &ReynoldsOptions::spacing_floor_m, "m",
           "Spacings below this are raised to it (for runs that may touch down). 0: a spacing "
           "<= 0 stops the solve with an error.")
        .non_negative();
    t.real("step_tolerance_m", &ReynoldsOptions::step_tolerance_m, "m",
           "Departure of the recess depth from linear between neighbouring samples that marks a "
           "step: faces crossed by one are sub-sampled so the flux through them conserves mass.")
        .positive();
    t.string("face_depth", &ReynoldsOptions::face_depth,
             "How the recess depth enters the film between two nodes. sampled: the rectangle between "
             "them is sampled and a step is placed where it is (faces it crosses become strips of "
             "segments in series, exact for piecewise-constant depth). cml_face_line: CML Air's rule, "
             "for comparisons with CML only: the depth at 10 (x faces) or 20 (y faces) points along "
             "the control-volume face, the face two films side by side at the largest and smallest "
             "of them covering the fractions that give their mean; a step parallel to the faces is "
             "solved as if it lay at the node of its control volume (an error of up to half a cell; "
             "docs/reynolds.md, docs/validation.md).")
        .choices({"sampled", "cml_face_line"});
    t.integer("threads", &ReynoldsOptions::threads,
              "Threads for the residual and Jacobian assembly and the Krylov solver (0: all cores). "
              "Results are bitwise the same for any count; on a machine whose cores are busy, 1 "
              "may be faster.")
        .min(0)
        .max(256);
    t.boolean("reuse_preconditioner", &ReynoldsOptions::reuse_preconditioner,
              "Keep the multigrid preconditioner from one Newton step, solve and time step to the "
              "next while it converges about as fast as when it was built (rebuilt when it slows "
              "down or fails); false builds a new one at every Newton step.");
    return t;
  }();
  return table;
}

ParamList ReynoldsOptions::params() { return table().list(); }

ReynoldsOptions ReynoldsOptions::from(const Params& p) { return table().read(p); }

namespace {

// Every second node, keeping both ends (nested grids: a coarse node is a fine node).
std::vector<std::size_t> every_other(std::size_t n) {
  std::vector<std::size_t> idx;
  for (std::size_t k = 0; k < n; k += 2) idx.push_back(k);
  if (idx.back() != n - 1) idx.push_back(n - 1);
  return idx;
}

}  // namespace

// Named, not anonymous: the solver's stages (external linkage) hold one.
namespace bearing_detail {
struct Interp {
  std::vector<std::uint32_t> i0;
  std::vector<double> w;  // weight of i0 + 1
};
}  // namespace bearing_detail
using bearing_detail::Interp;

namespace {

Interp interpolation(const std::vector<double>& coarse, const std::vector<double>& fine) {
  Interp t;
  std::size_t c = 0;
  for (double x : fine) {
    while (c + 2 < coarse.size() && coarse[c + 1] < x) ++c;
    t.i0.push_back(static_cast<std::uint32_t>(c));
    t.w.push_back(std::clamp((x - coarse[c]) / (coarse[c + 1] - coarse[c]), 0.0, 1.0));
  }
  return t;
}

// Depth of the finest level's samples nearest to a point: coarse sequencing levels
// only make a starting guess, so they read these instead of calling the geometry.
class NearestSample final : public RecessMap {
 public:
  explicit NearestSample(const Level& fine) : lv_(fine) {}
  double length_m() const override { return lv_.doubled_x_m().back(); }
  double width_m() const override { return lv_.doubled_y_m().back() - lv_.doubled_y_m().front(); }
  double depth_m(double x, double y) const override {
    const std::size_t I = nearest(lv_.doubled_x_m(), x), J = nearest(lv_.doubled_y_m(), y);
    return lv_.doubled_depth_m()[J * lv_.doubled_x_m().size() + I];
  }

 private:
  static std::size_t nearest(const std::vector<double>& c, double v) {
    const auto it = std::lower_bound(c.begin(), c.end(), v);
    if (it == c.begin()) return 0;
    if (it == c.end()) return c.size() - 1;
    const std::size_t k = std::size_t(it - c.begin());
    return v - c[k - 1] < c[k] - v ? k - 1 : k;
  }
  const Level& lv_;
};

// "35.1, 27.2 x99" for a stalled iteration: a run of equal printed values once, counted.
std::string history_text(const std::vector<double>& h) {
  std::vector<std::string> v;
  for (double x : h) {
    std::ostringstream os;
    os.precision(3);
    os << x;
    v.push_back(os.str());
  }
  std::string out;
  for (std::size_t k = 0; k < v.size();) {
    std::size_t n = 1;
    while (k + n < v.size() && v[k + n] == v[k]) ++n;
    out += (k ? ", " : "") + v[k] + (n > 2 ? " x" + std::to_string(n) : n == 2 ? ", " + v[k] : "");
    k += n;
  }
  return out;
}

}  // namespace

struct BearingSolver::Impl {
  struct Stage {
    std::unique_ptr<Level> level;
    std::unique_ptr<NewtonWork> work;
    std::unique_ptr<LinearSolver> linear, direct;
    BigVector<double> P, z, ph, logP;
    std::vector<std::size_t> fine_i, fine_j;  // this level's nodes on the finest grid
    Interp to_next_x, to_next_y;              // interpolation onto the next finer level
    double structured_dt = -1;                // time step the aggregates were made for (0: steady, -1: none)
  };

  Grid grid;
  AirProperties air;
  DiskMotion disk;
  const SlipModel* slip;
  ReynoldsOptions opt;
  Scales scales;
  std::unique_ptr<Team> team;  // before the stages: their levels and solvers use it
  std::vector<Stage> stages;   // coarsest first; back() is the grid of the solver
  std::unique_ptr<OutputWork> out_work;
  KrylovSpace krylov;

  // State of the last solve, for load_sensitivity().
  bool solved = false;
  bool solved_steady = false;  // the last converged solve had no squeeze term
  Attitude attitude;
  bool has_z = false;
  std::vector<double> dR[3];
  std::vector<double> dP[3];  // the last sensitivities dP/d(fh, pitch, roll), the next call's start
  bool have_dP = false;
  bool sensitivity_current = false;  // dP is about the last solve (predict_pressure)
  bool transient = false;            // the solve under way has a squeeze term

  Impl(Grid g, const RecessMap& geometry, const AirProperties& a, const DiskMotion& d, const SlipModel& s,
       ReynoldsOptions o)
      : grid(std::move(g)), air(a), disk(d), slip(&s), opt(std::move(o)) {
    if (grid.nx() < 3 || grid.ny() < 3) throw std::invalid_argument("Reynolds: the grid needs at least 3 x 3 nodes");
    if (grid.area_m2.size() != grid.size()) grid.compute_areas();
    if (opt.linear_solver != "auto" && opt.linear_solver != "multigrid" && opt.linear_solver != "direct")
      throw std::invalid_argument("Reynolds: [solver] linear_solver must be auto, multigrid or direct, not \"" +
                                  opt.linear_solver + "\"");
    if (!(opt.tolerance > 0) || opt.max_iterations < 1)
      throw std::invalid_argument("Reynolds: [solver] tolerance must be > 0 and max_iterations >= 1");
    if (opt.threads < 0) throw std::invalid_argument("Reynolds: [solver] threads must be >= 0 (0: all cores)");
    team = std::make_unique<Team>(opt.threads);
    if (!(air.pressure_Pa > 0) || !(air.viscosity_Pa_s > 0) || !(air.mean_free_path_m > 0))
      throw std::invalid_argument("Reynolds: the air's pressure, viscosity and mean free path must be > 0");
    scales = Scales::make(grid.x_m.back(), air);
    if (opt.face_depth != "sampled" && opt.face_depth != "cml_face_line")
      throw std::invalid_argument("Reynolds: [solver] face_depth must be sampled or cml_face_line, not \"" +
                                  opt.face_depth + "\"");
    SamplingOptions sampling;
    sampling.step_tolerance_m = opt.step_tolerance_m;
    sampling.cml_face_line = opt.face_depth == "cml_face_line";

    // Nested grids for sequencing, finest last.
    std::vector<std::vector<std::size_t>> xi{{}}, yj{{}};
    for (std::size_t i = 0; i < grid.nx(); ++i) xi[0].push_back(i);
    for (std::size_t j = 0; j < grid.ny(); ++j) yj[0].push_back(j);
    if (opt.grid_sequencing)
      while (true) {
        auto cx = every_other(xi.back().size()), cy = every_other(yj.back().size());
        if (cx.size() < std::size_t(opt.coarsest_nodes) || cy.size() < std::size_t(opt.coarsest_nodes)) break;
        std::vector<std::size_t> nxv, nyv;
        for (auto c : cx) nxv.push_back(xi.back()[c]);
        for (auto c : cy) nyv.push_back(yj.back()[c]);
        xi.push_back(std::move(nxv));
        yj.push_back(std::move(nyv));
      }
    if (opt.linear_solver != "direct") krylov.reserve((grid.nx() - 2) * (grid.ny() - 2), MultigridOptions{});
    stages.resize(xi.size());
    std::unique_ptr<NearestSample> samples;
    for (std::size_t l = 0; l < xi.size(); ++l) {
      Stage& s = stages[xi.size() - 1 - l];
      s.fine_i = xi[l];
      s.fine_j = yj[l];
      std::vector<double> xs, ys;
      for (auto i : s.fine_i) xs.push_back(grid.x_m[i]);
      for (auto j : s.fine_j) ys.push_back(grid.y_m[j]);
      s.level = std::make_unique<Level>(xs, ys, l == 0 ? geometry : *samples, disk, scales, sampling);
      if (l == 0) samples = std::make_unique<NearestSample>(*s.level);
      s.level->set_team(team.get());
      s.work = std::make_unique<NewtonWork>(*s.level);
      const std::size_t n1 = s.level->nx() - 2, n2 = s.level->ny() - 2;
      if (opt.linear_solver == "direct")
        s.linear = make_direct_solver(n1, n2);
      else
        s.linear = make_multigrid_solver(n1, n2, krylov, MultigridOptions{}, team.get());
      s.P.assign(s.level->nodes(), 1.0);
      s.logP.assign(s.level->nodes(), 0.0);
      s.z.assign(s.level->nodes(), 0.0);
      s.ph.assign(s.level->nodes(), 0.0);
    }
    stages.back().level->release_samples();
    for (std::size_t l = 0; l + 1 < stages.size(); ++l) {
      stages[l].to_next_x = interpolation(stages[l].level->x_m(), stages[l + 1].level->x_m());
      stages[l].to_next_y = interpolation(stages[l].level->y_m(), stages[l + 1].level->y_m());
    }
    out_work = std::make_unique<OutputWork>(grid, disk);
    for (auto& v : dR) v.assign(stages.back().level->unknowns(), 0.0);
    for (auto& v : dP) v.assign(stages.back().level->unknowns(), 0.0);
  }

  double tolerance_of(const Transient* tr) const { return tr && tr->tolerance > 0 ? tr->tolerance : opt.tolerance; }

  NewtonOptions newton_options(bool finest, double tolerance) const {
    NewtonOptions n;
    // A coarse level only feeds an interpolated guess whose residual on the next grid
    // is O(1) at the steps whatever the coarse accuracy: stop it early.
    n.tolerance = finest ? tolerance : std::max(tolerance, 1e-3);
    n.max_iterations = opt.max_iterations;
    n.verbose = opt.verbose;
    n.reuse_preconditioner = opt.reuse_preconditioner;
    // A time step's film starts extrapolated to r ~ 1e-3 against a film tolerance of
    // 3e-6: its first linear solve goes to tolerance / (2 r) of the residual, between
    // 0.1 r and r (newton.cpp), so that one Newton step lands within the tolerance in
    // the fewest FGMRES iterations (2.2 per step on the CML femto at 257^2, against 2.9
    // at 0.1 r; at r alone the steps in contact took more Newton steps;
    // docs/performance.md, "Time steps"). Steady solves keep Eisenstat-Walker's r: a
    // design evaluation near a fold (docs/design.md's example) took another path to
    // "no equilibrium" with 0.1 r.
    n.first_forcing = transient ? 0.1 : 1.0;
    return n;
  }

  void prolong(Stage& c, Stage& f) {
    for (std::size_t k = 0; k < c.P.size(); ++k) c.logP[k] = std::log(c.P[k]);
    const std::size_t cnx = c.level->nx(), fnx = f.level->nx(), fny = f.level->ny();
    for (std::size_t j = 0; j < fny; ++j) {
      const std::size_t j0 = c.to_next_y.i0[j];
      const double wy = c.to_next_y.w[j];
      for (std::size_t i = 0; i < fnx; ++i) {
        const std::size_t i0 = c.to_next_x.i0[i];
        const double wx = c.to_next_x.w[i];
        const double* p0 = &c.logP[j0 * cnx + i0];
        const double* p1 = p0 + cnx;
        // Bilinear in ln P: closer to the exponential outlet layers and always
        // positive; measured one Newton iteration fewer per level than bilinear in P.
        const double v = std::exp((1 - wy) * ((1 - wx) * p0[0] + wx * p0[1]) + wy * ((1 - wx) * p1[0] + wx * p1[1]));
        const bool edge = i == 0 || j == 0 || i + 1 == fnx || j + 1 == fny;
        f.P[j * fnx + i] = edge ? 1.0 : v;
      }
    }
  }

  // Injection of a fine-grid nodal field onto a stage (its nodes are fine nodes).
  void inject(std::span<const double> fine, const Stage& s, BigVector<double>& out) const {
    const std::size_t nx = s.fine_i.size();
    for (std::size_t j = 0; j < s.fine_j.size(); ++j)
      for (std::size_t i = 0; i < nx; ++i) out[j * nx + i] = fine[grid.index(s.fine_i[i], s.fine_j[j])];
  }

  // `cold`: the solve starts from P = 1 (or an interpolated coarse solution), so the
  // Jacobian's couplings may differ much from the last solve's.
  void prepare(Stage& s, const Attitude& a, std::span<const double> z, const Transient* tr, bool cold) {
    const bool finest = &s == &stages.back();
    // The squeeze term adds sigma A H / dt to the diagonal, which changes which
    // couplings are strong: a new preconditioner when the time step changes by more than
    // a quarter (or the steady problem becomes transient or back), and after a cold
    // start. Backward Euler's dt on the first step and BDF2's 2/3 dt after it differ by
    // 1.5: kept across that (a 2x rule), the first step's preconditioner took 4 FGMRES
    // iterations per step for the rest of the run, a rebuilt one 2-3 (CML femto, 257^2).
    const double dt = tr ? tr->dt_s : 0.0;
    const bool same_dt = (dt == 0) == (s.structured_dt == 0) && s.structured_dt >= 0 &&
                         (dt == 0 || (dt < 1.25 * s.structured_dt && s.structured_dt < 1.25 * dt));
    if (cold || !same_dt) {
      s.work->preconditioner_stale = true;
      s.structured_dt = dt;
    }
    std::span<const double> zs;
    if (!z.empty()) {
      if (finest) {
        std::copy(z.begin(), z.end(), s.z.begin());
      } else {
        inject(z, s, s.z);
      }
      zs = s.z;
    }
    s.level->set_spacing(a, zs, opt.spacing_floor_m);
    if (tr) {
      inject(tr->ph_previous, s, s.ph);
      s.level->set_transient(tr->dt_s, s.ph);
    } else {
      s.level->set_transient(0, {});
    }
  }

  NewtonResult run(Stage& s, bool finest, double tolerance, const char* what, SolveTiming& t) {
    char label[64];
    std::snprintf(label, sizeof label, "%s %zux%zu", what, s.level->nx(), s.level->ny());
    const NewtonResult r = newton(*s.level, *slip, *s.linear, s.direct, s.P, *s.work, newton_options(finest, tolerance), label);
    t.evaluate_s += s.work->evaluate_s;
    t.linear_setup_s += s.work->setup_s;
    t.linear_solve_s += s.work->solve_s;
    return r;
  }

  void solve(BearingSolution& out, const Attitude& a, std::span<const double> initial, std::span<const double> z,
             const Transient* tr) {
    const auto t0 = std::chrono::steady_clock::now();
    solved = false;
    solved_steady = false;
    sensitivity_current = false;
    transient = tr != nullptr;
    const std::size_t n = grid.size();
    if (!initial.empty() && initial.size() != n)
      throw std::invalid_argument("Reynolds: the initial pressure has " + std::to_string(initial.size()) +
                                  " values, the grid has " + std::to_string(n) + " nodes");
    if (!z.empty() && z.size() != n)
      throw std::invalid_argument("Reynolds: z_disk_m has " + std::to_string(z.size()) + " values, the grid has " +
                                  std::to_string(n) + " nodes");
    if (tr) {
      if (!(tr->dt_s > 0)) throw std::invalid_argument("Reynolds: Transient::dt_s must be > 0");
      if (!(tr->tolerance >= 0) || tr->tolerance > 1e-2)
        throw std::invalid_argument("Reynolds: Transient::tolerance must be in [0, 1e-2]");
      if (tr->ph_previous.size() != n)
        throw std::invalid_argument("Reynolds: Transient::ph_previous has " + std::to_string(tr->ph_previous.size()) +
                                    " values, the grid has " + std::to_string(n) + " nodes");
    }
    if (!std::isfinite(a.fh_m) || !std::isfinite(a.pitch_rad) || !std::isfinite(a.roll_rad))
      throw std::invalid_argument("Reynolds: the attitude is not finite");
    Stage& fine = stages.back();
    if (out.sequence_iterations.capacity() < stages.size()) out.sequence_iterations.reserve(stages.size());
    // Room for the longest history, so that a later solve taking more Newton steps
    // than the first does not allocate.
    const std::size_t longest = std::size_t(std::max(opt.max_iterations, 0)) + 1;
    if (out.residual_history.capacity() < longest) out.residual_history.reserve(longest);
    out.sequence_iterations.clear();
    out.timing = SolveTiming{};
    bool warm = !initial.empty();
    prepare(fine, a, z, tr, !warm);
    if (warm) {
      for (std::size_t k = 0; k < n; ++k) {
        const double p = initial[k] / air.pressure_Pa;
        if (!(p > 0) || !std::isfinite(p))
          throw std::invalid_argument("Reynolds: the initial pressure must be positive and finite");
        fine.P[k] = p;
      }
      for (std::size_t i = 0; i < grid.nx(); ++i) fine.P[grid.index(i, 0)] = fine.P[grid.index(i, grid.ny() - 1)] = 1;
      for (std::size_t j = 0; j < grid.ny(); ++j) fine.P[grid.index(0, j)] = fine.P[grid.index(grid.nx() - 1, j)] = 1;
    }
    const double tol = tolerance_of(tr);
    NewtonResult r;
    if (warm) r = run(fine, true, tol, "warm", out.timing);
    if (!warm || !r.converged) {
      // Cold start (or a warm start that failed): sequence from the coarsest grid.
      for (std::size_t l = 0; l + 1 < stages.size(); ++l) {
        Stage& s = stages[l];
        prepare(s, a, z, tr, true);
        if (l == 0) std::fill(s.P.begin(), s.P.end(), 1.0);
        const NewtonResult rc = run(s, false, tol, "sequence", out.timing);
        out.sequence_iterations.push_back(rc.iterations);
        if (!rc.finite) std::fill(s.P.begin(), s.P.end(), 1.0);
        prolong(s, stages[l + 1]);
      }
      if (stages.size() == 1) std::fill(fine.P.begin(), fine.P.end(), 1.0);
      if (warm) prepare(fine, a, z, tr, true);
      r = run(fine, true, tol, "fine", out.timing);
    }
    const std::vector<double>& hist = fine.work->history;
    out.residual_history.assign(hist.begin(), hist.end());
    out.iterations = r.iterations;
    out.residual = r.residual;
    out.converged = r.converged;
    out.linear_iterations = fine.work->linear_iterations;
    out.linear_fallbacks = fine.work->fallbacks;
    out.linear_setups = fine.work->setups;
    if (!r.finite) {
      throw ConvergenceError("Reynolds solve produced a non-finite residual or Jacobian (" + r.where +
                                 ") after " + std::to_string(r.iterations) + " Newton iterations (history: " +
                                 history_text(hist) + ")",
                             hist);
    }
    if (!r.converged) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "Reynolds solve did not converge in %d Newton iterations: residual %.3g > tolerance %.3g",
                    r.iterations, r.residual, tol);
      throw ConvergenceError(std::string(buf) + " (history: " + history_text(hist) + ")", hist);
    }
    const auto t_out = std::chrono::steady_clock::now();
    fill_outputs(*fine.level, grid, air, *slip, fine.P, opt.spacing_floor_m, opt.shear, *out_work, out);
    solved = true;
    solved_steady = tr == nullptr;
    attitude = a;
    has_z = !z.empty();
    const auto t1 = std::chrono::steady_clock::now();
    out.timing.outputs_s = std::chrono::duration<double>(t1 - t_out).count();
    out.wall_s = std::chrono::duration<double>(t1 - t0).count();
  }

  LoadSensitivity sensitivity(double tolerance) {
    if (!solved) throw std::logic_error("BearingSolver::load_sensitivity: no converged solve to differentiate");
    Stage& s = stages.back();
    Level& lv = *s.level;
    NewtonWork& w = *s.work;
    const std::size_t nu = lv.unknowns();
    std::span<const double> zs;
    if (has_z) zs = s.z;
    // dR/d(attitude) by central differences of the residual at the converged P (the
    // spacing is affine in the attitude, so the truncation error is tiny);
    // perturbations move the smallest spacing by 1e-4 of itself.
    const double dh = 1e-4 * std::max(lv.min_segment_h_m(), 1e-12);
    const double L = grid.x_m.back(), half_b = 0.5 * (grid.y_m.back() - grid.y_m.front());
    const double step[3] = {dh, dh / L, dh / half_b};
    for (int c = 0; c < 3; ++c) {
      Attitude ap = attitude, am = attitude;
      double* fp = c == 0 ? &ap.fh_m : c == 1 ? &ap.pitch_rad : &ap.roll_rad;
      double* fm = c == 0 ? &am.fh_m : c == 1 ? &am.pitch_rad : &am.roll_rad;
      *fp += step[c];
      *fm -= step[c];
      lv.set_spacing(ap, zs, opt.spacing_floor_m);
      lv.evaluate(s.P, w.R_trial, nullptr, *slip);
      std::copy(w.R_trial.begin(), w.R_trial.end(), dR[c].begin());
      lv.set_spacing(am, zs, opt.spacing_floor_m);
      lv.evaluate(s.P, w.R_trial, nullptr, *slip);
      for (std::size_t k = 0; k < nu; ++k) dR[c][k] = -(dR[c][k] - w.R_trial[k]) / (2 * step[c]);
    }
    lv.set_spacing(attitude, zs, opt.spacing_floor_m);
    // The Jacobian at the converged P (the last Newton step may have skipped it).
    if (!w.jacobian_current) {
      lv.evaluate(s.P, w.R, &w.J, *slip);
      scaled_residual(w.J, w.R, w.scale);
      w.jacobian_current = true;
    }
    // Right-hand sides row-scaled as in the Newton steps.
    for (int c = 0; c < 3; ++c)
      for (std::size_t k = 0; k < nu; ++k) dR[c][k] *= w.scale[k];
    // The reported stiffness needs a few digits (at 1e-6 it changes in the 6th digit
    // against 1e-8), not the tolerance of a Newton step's final solve. Each column
    // starts from the last call's (the steady iteration asks at nearby attitudes),
    // under the preconditioner the Newton steps used, rebuilt only if that fails.
    LinearSolver* ls = s.linear.get();
    for (std::size_t k = 0; k < nu; ++k) w.weights[k] = s.P[lv.unknown_node()[k]];
    ls->set_interpolation_weights(w.weights);
    const bool lagged = ls->keeps_preconditioner() && s.work->preconditioner_ready;
    if (lagged)
      ls->set_operator(w.J, w.scale);
    else
      ls->setup(w.J, w.scale, true);
    LoadSensitivity S{};
    const auto& unode = lv.unknown_node();
    for (int c = 0; c < 3; ++c) {
      std::vector<double>& x = dP[c];
      int li = ls->solve(dR[c], x, tolerance, have_dP);
      if (li < 0 && lagged && ls == s.linear.get()) {
        ls->setup(w.J, w.scale, true);
        li = ls->solve(dR[c], x, tolerance, false);
      }
      if (li < 0) {
        if (!s.direct) s.direct = make_direct_solver(w.J.n1, w.J.n2);
        if (ls != s.direct.get()) s.direct->setup(w.J, w.scale);
        ls = s.direct.get();
        li = ls->solve(dR[c], x, tolerance);
        if (li < 0) throw std::runtime_error("BearingSolver::load_sensitivity: the Jacobian is singular");
      }
      if (opt.verbose) std::fprintf(stderr, "reynolds sensitivity %d: linear %d (%s)\n", c, li, ls->name());
      double f = 0, mx = 0, my = 0;
      for (std::size_t k = 0; k < nu; ++k) {
        const std::size_t nd = unode[k];
        const double g = air.pressure_Pa * x[k] * grid.area_m2[nd];
        f += g;
        mx += g * grid.x_m[nd % grid.nx()];
        my += g * grid.y_m[nd / grid.nx()];
      }
      S[0][c] = f;
      S[1][c] = mx;
      S[2][c] = my;
    }
    have_dP = true;
    sensitivity_current = true;
    return S;
  }

  bool predict(const Attitude& a, std::span<double> out) const {
    if (!sensitivity_current || out.size() != grid.size()) return false;
    const Stage& s = stages.back();
    const auto& unode = s.level->unknown_node();
    const double d[3] = {a.fh_m - attitude.fh_m, a.pitch_rad - attitude.pitch_rad, a.roll_rad - attitude.roll_rad};
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = s.P[k] * air.pressure_Pa;
    for (std::size_t k = 0; k < unode.size(); ++k) {
      const double p = s.P[unode[k]] + d[0] * dP[0][k] + d[1] * dP[1][k] + d[2] * dP[2][k];
      if (!(p > 0) || !std::isfinite(p)) return false;
      out[unode[k]] = p * air.pressure_Pa;
    }
    return true;
  }

  // The linearised film about the last converged steady solve (film_response.hpp).
  FilmResponse film_response(const FilmResponseOptions& o) {
    if (!solved || !solved_steady)
      throw std::logic_error("BearingSolver::film_response needs a converged steady solve to linearise about");
    Stage& s = stages.back();
    Level& lv = *s.level;
    NewtonWork& w = *s.work;
    const std::size_t nu = lv.unknowns();
    const auto& unode = lv.unknown_node();
    std::span<const double> zs;
    if (has_z) zs = s.z;
    auto m = std::make_unique<FilmResponse::Impl>();
    m->opt = o;
    m->n = nu;
    m->node.assign(unode.begin(), unode.end());
    m->grid_nodes = grid.nx() * grid.ny();
    // The steady Jacobian at the converged P, into buffers of its own (the Newton
    // work keeps its state for the next solve).
    lv.set_spacing(attitude, zs, opt.spacing_floor_m);
    lv.set_transient(0, {});
    m->J.resize(w.J.n1, w.J.n2);
    lv.evaluate(s.P, w.R_trial, &m->J, *slip);
    const double sigma = scales.sigma_s, inv_href = 1.0 / scales.h_ref_m;
    m->D.resize(nu);
    const auto& area = lv.area();
    const auto& cvh = lv.cv_h_m();
    for (std::size_t k = 0; k < nu; ++k) m->D[k] = sigma * area[k] * cvh[k] * inv_href;
    // dR/da and d(cv H)/da by central differences, as load_sensitivity(); the spacing
    // is affine in the attitude (floored nodes stay floored: their dH/da is 0).
    const double dh = 1e-4 * std::max(lv.min_segment_h_m(), 1e-12);
    const double L = grid.x_m.back(), half_b = 0.5 * (grid.y_m.back() - grid.y_m.front());
    const double step[3] = {dh, dh / L, dh / half_b};
    std::vector<double> hp(nu);
    Eigen::Matrix<double, 3, 3> shear_p, shear_m;
    for (int c = 0; c < 3; ++c) {
      Attitude ap = attitude, am = attitude;
      double* fp = c == 0 ? &ap.fh_m : c == 1 ? &ap.pitch_rad : &ap.roll_rad;
      double* fm = c == 0 ? &am.fh_m : c == 1 ? &am.pitch_rad : &am.roll_rad;
      *fp += step[c];
      *fm -= step[c];
      m->Ra[c].resize(nu);
      m->G[c].resize(nu);
      lv.set_spacing(ap, zs, opt.spacing_floor_m);
      lv.evaluate(s.P, w.R_trial, nullptr, *slip);
      std::copy(w.R_trial.begin(), w.R_trial.end(), m->Ra[c].begin());
      std::copy(cvh.begin(), cvh.end(), hp.begin());
      const auto sp = shear_loads(lv, grid, air, *slip, s.P, opt.spacing_floor_m, opt.shear, *out_work);
      lv.set_spacing(am, zs, opt.spacing_floor_m);
      lv.evaluate(s.P, w.R_trial, nullptr, *slip);
      const auto sm = shear_loads(lv, grid, air, *slip, s.P, opt.spacing_floor_m, opt.shear, *out_work);
      for (std::size_t k = 0; k < nu; ++k) {
        m->Ra[c][k] = (m->Ra[c][k] - w.R_trial[k]) / (2 * step[c]);
        const double dH = (hp[k] - cvh[k]) / (2 * step[c]) * inv_href;
        m->G[c][k] = sigma * area[k] * s.P[unode[k]] * dH;
      }
      for (int r = 0; r < 3; ++r) m->Fa(3 + r, c) = (sp[r] - sm[r]) / (2 * step[c]);
    }
    lv.set_spacing(attitude, zs, opt.spacing_floor_m);
    // Load rows per unit P of the unknowns: the pressure force and its first moments,
    // then the shear's (exact derivative of its difference formula).
    std::array<std::vector<double>, 3> gs;
    shear_gradient(lv, grid, air, *slip, s.P, opt.spacing_floor_m, opt.shear, *out_work, gs);
    for (auto& r : m->rows) r.resize(nu);
    for (std::size_t k = 0; k < nu; ++k) {
      const std::size_t nd = unode[k];
      const double g = air.pressure_Pa * grid.area_m2[nd];
      m->rows[0][k] = g;
      m->rows[1][k] = g * grid.x_m[nd % grid.nx()];
      m->rows[2][k] = g * grid.y_m[nd / grid.nx()];
      for (int r = 0; r < 3; ++r) m->rows[3 + r][k] = gs[r][nd];
    }
    m->symbolic = std::make_unique<ComplexSymbolic>(w.J.n1, w.J.n2);
    m->team = std::make_unique<Team>(opt.threads);
    m->build();
    return FilmResponse(std::move(m));
  }
};

BearingSolver::BearingSolver(Grid grid, const RecessMap& geometry, const AirProperties& air,
                             const DiskMotion& disk, const SlipModel& slip, ReynoldsOptions options)
    : impl_(std::make_unique<Impl>(std::move(grid), geometry, air, disk, slip, std::move(options))) {}

BearingSolver::~BearingSolver() = default;

BearingSolution BearingSolver::solve(const Attitude& attitude, std::span<const double> initial,
                                     std::span<const double> z_disk_m, const Transient* transient) {
  BearingSolution s;
  impl_->solve(s, attitude, initial, z_disk_m, transient);
  return s;
}

void BearingSolver::solve_into(BearingSolution& out, const Attitude& attitude, std::span<const double> initial,
                               std::span<const double> z_disk_m, const Transient* transient) {
  impl_->solve(out, attitude, initial, z_disk_m, transient);
}

void BearingSolver::forget_warm_state() {
  for (auto& s : impl_->stages) s.work->preconditioner_stale = true;
  for (auto& v : impl_->dP) std::fill(v.begin(), v.end(), 0.0);
  impl_->have_dP = false;
}

bool BearingSolver::predict_pressure(const Attitude& attitude, std::span<double> out_Pa) const {
  return impl_->predict(attitude, out_Pa);
}

LoadSensitivity BearingSolver::load_sensitivity(double tolerance) const {
  if (!(tolerance > 0) || tolerance >= 1)
    throw std::invalid_argument("BearingSolver::load_sensitivity: the tolerance must be in (0, 1)");
  return impl_->sensitivity(tolerance);
}

FilmResponse BearingSolver::film_response(const FilmResponseOptions& options) const {
  return impl_->film_response(options);
}

const Grid& BearingSolver::grid() const { return impl_->grid; }
const ReynoldsOptions& BearingSolver::options() const { return impl_->opt; }
const std::vector<double>& BearingSolver::depth_m() const { return impl_->stages.back().level->node_depth_m(); }

}  // namespace hdisim
