// Validation: hdisim against CML Air's own flying attitude for its femto sample
// (Run.dat with use_imf = 1, standard air; docs/validation.md, "Agreement with CML
// Air"). CML's figures (CML Air Quick4 rebuilt from its public source, issue 19):
//   257^2:                 hm 9.5998 nm, pitch 45.448 urad, roll 0.863 urad
//   257^2, zero thickness: hm 9.5037 nm, pitch 45.957 urad (no shear moment)
//   513^2:                 hm 9.6899 nm, pitch 45.994 urad, roll 0.753 urad
// On CML's own adapted 257^2 grid (cml_geometry_257/), with CML's definitions, hdisim
// must land on CML's 257^2 answer.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "../../framework/src/reynolds/cml_face_line.hpp"
#include "../geometry/test_util.hpp"
#include "cml_sample.hpp"
#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/config/loader.hpp"
#include "hdisim/geometry/cml_rail.hpp"
#include "hdisim/cml/cml_import.hpp"
#include "hdisim/geometry/cml_run.hpp"
#include "hdisim/steady/steady_solver.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace hdisim {
namespace {

// CML's 257^2 grid: x/L from the leading edge, y/L from the ID edge.
Grid cml_grid_257(double length_m, double width_m) {
  const auto dir = test::cml_sample() / "cml_geometry_257";
  Grid g;
  for (double x : test::read_numbers(test::read_file(dir / "x.dat"))) g.x_m.push_back(x * length_m);
  for (double y : test::read_numbers(test::read_file(dir / "y.dat"))) g.y_m.push_back(y * length_m - 0.5 * width_m);
  g.x_m.front() = 0;  // exactly, against the files' 15 digits
  g.x_m.back() = length_m;
  g.y_m.front() = -0.5 * width_m;
  g.y_m.back() = 0.5 * width_m;
  return g;
}

// Every cell halved, `times` times: the same grid structure 2^times finer.
Grid bisected(Grid g, int times) {
  for (int t = 0; t < times; ++t)
    for (auto* c : {&g.x_m, &g.y_m}) {
      std::vector<double> f;
      for (std::size_t k = 0; k + 1 < c->size(); ++k) f.insert(f.end(), {(*c)[k], 0.5 * ((*c)[k] + (*c)[k + 1])});
      f.push_back(c->back());
      *c = std::move(f);
    }
  g.compute_areas();
  return g;
}

// CML's evaluation of the intermolecular force (force.f90, getfxp): per interior node,
// the plane's spacing at the node plus the mean depth of the x face upstream of it
// (recssi(i, j): the face between nodes i-1 and i, sampled along its length), times
// the control-volume area; the edge nodes carry none. hdisim evaluates it with the
// node's own depth, on every node.
class CmlImfEvaluation final : public AdhesionModel {
 public:
  CmlImfEvaluation(std::shared_ptr<AdhesionModel> inner, const Grid& g, const RecessMap& geometry)
      : inner_(std::move(inner)), offset_m_(g.size(), 0.0), edge_(g.size(), true), work_(g.size()) {
    for (std::size_t j = 1; j + 1 < g.ny(); ++j)
      for (std::size_t i = 1; i + 1 < g.nx(); ++i) {
        const double xf = 0.5 * (g.x_m[i - 1] + g.x_m[i]);
        const double y0 = 0.5 * (g.y_m[j - 1] + g.y_m[j]), y1 = 0.5 * (g.y_m[j] + g.y_m[j + 1]);
        const auto face = reynolds::cml_face_line(geometry, xf, y0, xf, y1, reynolds::kCmlXFaceSamples);
        offset_m_[g.index(i, j)] = face.mean_m - geometry.depth_m(g.x_m[i], g.y_m[j]);
        edge_[g.index(i, j)] = false;
      }
  }
  void pressure(std::span<const double> h, std::span<double> p, std::span<double> dp) const override {
    for (std::size_t k = 0; k < h.size(); ++k) work_[k] = h[k] + offset_m_[k];
    inner_->pressure(work_, p, dp);
    for (std::size_t k = 0; k < h.size(); ++k)
      if (edge_[k]) {
        p[k] = 0;
        if (!dp.empty()) dp[k] = 0;
      }
  }

 private:
  std::shared_ptr<AdhesionModel> inner_;
  std::vector<double> offset_m_;
  std::vector<bool> edge_;
  mutable std::vector<double> work_;
};

struct Flying {
  std::vector<std::string> overrides;  // on the imported config, as --set
  bool cml_grid = false;               // CML's 257^2 grid instead of hdisim's own
  int bisect = 0;                      // that grid with every cell halved this often
  bool cml_imf = false;                // CML's evaluation of the intermolecular force
};

struct Flight {
  double fh_nm, pitch_urad, roll_urad;
};

// The sample as `hdisim import cml` writes it, flown as `setup` says.
Flight fly(const Flying& setup) {
  PluginRegistry reg;
  reg.scan(HDISIM_PLUGIN_DIR);
  const auto rail = test::cml_sample() / "Rail.dat";
  const CmlImport imp = cml_to_config(read_cml_run(test::cml_sample() / "Run.dat"), read_cml_rail(rail), rail.string());
  const RunConfig cfg = load_config_text(run_schema(), imp.toml, "cml_sample.toml", setup.overrides, reg);
  SliderCase c = make_case(cfg, reg);
  if (setup.cml_grid || setup.bisect > 0) {
    ReynoldsOptions o = ReynoldsOptions::from(cfg.section("solver"));
    o.shear = ShearOptions::from(cfg.section("shear"));
    Grid g = setup.cml_grid ? cml_grid_257(c.slider.length_m, c.slider.width_m) : c.solver->grid();
    c.solver = std::make_unique<BearingSolver>(bisected(std::move(g), setup.bisect), *c.geometry, c.air, c.disk,
                                               *c.slip.object, o);
  }
  if (setup.cml_imf && c.adhesion)
    c.adhesion.object = std::make_shared<CmlImfEvaluation>(c.adhesion.object, c.solver->grid(), *c.geometry);
  c.surface = std::make_unique<SurfaceForces>(c.solver->grid(), c.disk,
                                              SurfacePlugins{c.contact.get(), c.adhesion.get(), c.friction.get()});
  const SteadyResult r = solve_steady(steady_problem(c), c.attitude, SteadyOptions::from(cfg.section("steady")));
  EXPECT_TRUE(r.converged) << r.failure;
  const Flight f{r.attitude.fh_m * 1e9, r.attitude.pitch_rad * 1e6, r.attitude.roll_rad * 1e6};
  std::string all;
  for (const auto& o : setup.overrides) all += " " + o;
  std::printf("%s grid %zux%zu%s%s: fh %.4f nm, pitch %.3f urad, roll %.3f urad\n",
              setup.cml_grid ? "CML's" : "hdisim's", c.grid().nx(), c.grid().ny(), all.c_str(),
              setup.cml_imf ? " CML's IMF" : "", f.fh_nm, f.pitch_urad, f.roll_urad);
  return f;
}

constexpr const char* kCmlFaces = "solver.face_depth=cml_face_line";

// With CML's definitions (its face rule, its intermolecular-force evaluation; the import
// already writes its air, its 9.81 N/kg and its shear) on CML's grid, hdisim lands on
// CML's 257^2 answer, with and without the shear's moment.
TEST(CmlSample, CmlsDefinitionsOnCmlsGridGiveCmlsAnswer) {
  REQUIRE_CML_SAMPLE("cml_geometry_257/x.dat");
  REQUIRE_CML_SAMPLE("Run.dat");
  const Flight f = fly({{kCmlFaces}, true, 0, true});
  EXPECT_NEAR(f.fh_nm, 9.5998, 0.001 * 9.5998);
  EXPECT_NEAR(f.pitch_urad, 45.448, 0.001 * 45.448);
  EXPECT_NEAR(f.roll_urad, 0.863, 0.05);
  const Flight thin = fly({{kCmlFaces, "steady.in_plane_moments=false"}, true, 0, true});
  EXPECT_NEAR(thin.fh_nm, 9.5037, 0.001 * 9.5037);
  EXPECT_NEAR(thin.pitch_urad, 45.957, 0.001 * 45.957);
  // hdisim's own face rule on the same grid: the face rule is 0.047 nm of the 0.217 nm
  // between CML's 257^2 answer and hdisim's on its own 257^2 grid (9.816 nm); the grid
  // is the rest (docs/validation.md, "The causes, one by one").
  const Flight own = fly({{}, true, 0, false});
  EXPECT_NEAR(own.fh_nm - f.fh_nm, 0.045, 0.005);
  EXPECT_NEAR(own.pitch_urad - f.pitch_urad, 0.50, 0.05);
}

// A long study (--gtest_also_run_disabled_tests; minutes at 2049^2): one flight per
// call, chosen by environment variables, for the tables of docs/validation.md.
//   GRID=own|cml  BISECT=k  FACES=sampled|cml_face_line  IMF=cml|own  SET="a=b c=d"
TEST(CmlSample, DISABLED_Study) {
  REQUIRE_CML_SAMPLE("cml_geometry_257/x.dat");
  auto env = [](const char* name, const char* fallback) {
    const char* v = std::getenv(name);
    return std::string(v ? v : fallback);
  };
  Flying s;
  s.cml_grid = env("GRID", "own") == "cml";
  s.bisect = std::atoi(env("BISECT", "0").c_str());
  s.cml_imf = env("IMF", "own") == "cml";
  s.overrides.push_back("solver.face_depth=" + env("FACES", "sampled"));
  std::string set = env("SET", "");
  for (std::size_t a = 0; a < set.size();) {
    std::size_t b = set.find(' ', a);
    if (b == std::string::npos) b = set.size();
    if (b > a) s.overrides.push_back(set.substr(a, b - a));
    a = b + 1;
  }
  fly(s);
}

}  // namespace
}  // namespace hdisim
