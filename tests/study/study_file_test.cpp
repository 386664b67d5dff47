// The system shall read a study file into its cases (the axes' product or zip, with
// the per-case overrides), name each case by its values, and refuse a bad study with
// one message at the study line, using the config checker's own words for a bad
// config key or value.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hdisim/config/reference.hpp"
#include "hdisim/study/study.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace {

namespace fs = std::filesystem;
using hdisim::ConfigError;
using hdisim::study::Case;
using hdisim::study::Study;

const std::string kBase = std::string(HDISIM_SOURCE_DIR) + "/configs/femto_mtp.toml";

fs::path write(const std::string& name, const std::string& text) {
  const auto dir = fs::temp_directory_path() / ("hdisim_study_file_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p;
}

std::string header(const std::string& more = "") {
  return "[study]\nbase = \"" + kBase + "\"\n" + more;
}

Study load(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return hdisim::study::load_study(write("s.toml", text), overrides);
}

// The message of the ConfigError a study gives (when loading or checking its cases).
std::string failure(const std::string& text, bool check = false, const std::vector<std::string>& overrides = {}) {
  try {
    const Study s = load(text, overrides);
    if (check) {
      hdisim::PluginRegistry registry;
      registry.scan(HDISIM_PLUGIN_DIR);
      hdisim::study::check_cases(s, registry);
    }
  } catch (const std::exception& e) {
    const std::string dir = (fs::temp_directory_path() / ("hdisim_study_file_" + std::to_string(::getpid()))).string();
    std::string m = e.what();
    for (std::size_t at; (at = m.find(dir + "/")) != std::string::npos;) m.erase(at, dir.size() + 1);
    return m;
  }
  ADD_FAILURE() << "study accepted:\n" << text;
  return {};
}

std::vector<std::string> ids(const Study& s) {
  std::vector<std::string> out;
  for (const Case& c : s.cases) out.push_back(c.id);
  return out;
}

std::vector<std::string> texts(const Case& c) {
  std::vector<std::string> out;
  for (const auto& s : c.settings) out.push_back(s.text());
  return out;
}

TEST(StudyFile, ProductOfAxesFirstAxisSlowest) {
  const Study s = load(header() +
                       "[set]\noutput.plots = false\n"
                       "[[axis]]\nkey = \"slider.abs\"\nvalues = [\"abs/femto_mtp_100um.toml\", \"abs/femto_mtp_60um.toml\"]\n"
                       "[[axis]]\nkey = \"disk.rpm\"\nvalues = [7200, 10000.0, 1.5e4]\n");
  EXPECT_EQ(s.command, "steady");
  EXPECT_EQ(s.base, fs::path(kBase).lexically_normal());
  EXPECT_EQ(ids(s), (std::vector<std::string>{"femto_mtp_100um-7200", "femto_mtp_100um-10000", "femto_mtp_100um-15000",
                                              "femto_mtp_60um-7200", "femto_mtp_60um-10000", "femto_mtp_60um-15000"}));
  // Fixed settings first; values go back as TOML (a string stays quoted, a real stays a real).
  EXPECT_EQ(texts(s.cases[4]), (std::vector<std::string>{"output.plots=false", "slider.abs=\"abs/femto_mtp_60um.toml\"",
                                                         "disk.rpm=10000.0"}));
  EXPECT_EQ(texts(s.cases[0])[2], "disk.rpm=7200");
  EXPECT_EQ(s.axes[1].shown, (std::vector<std::string>{"7200", "10000.0", "15000.0"}));
  EXPECT_EQ(s.output_dir, fs::path("out/s"));
  // Each axis value remembers its line, for the checker's messages.
  EXPECT_EQ(s.cases[4].settings[2].origin.line, 10);
  EXPECT_EQ(s.cases[4].settings[2].origin.column, 17);
  EXPECT_EQ(s.metrics, hdisim::study::default_metrics("steady"));
}

TEST(StudyFile, ZipTakesTheNthValuesTogetherAndOneAxisMaySetSeveralKeys) {
  const Study s = load(header("combine = \"zip\"\n") +
                       "[[axis]]\nkey = [\"grid.nx\", \"grid.ny\"]\nvalues = [65, 129]\n"
                       "[[axis]]\nkey = \"disk.rpm\"\nvalues = [5400.0, 7200.0]\nlabels = [\"slow\", \"fast\"]\n");
  EXPECT_EQ(ids(s), (std::vector<std::string>{"65-slow", "129-fast"}));
  EXPECT_EQ(texts(s.cases[1]), (std::vector<std::string>{"grid.nx=129", "grid.ny=129", "disk.rpm=7200.0"}));
  EXPECT_EQ(s.axes[0].column(), "grid.nx+grid.ny");
}

TEST(StudyFile, CaseOverridesApplyWhereTheAxisValuesMatch) {
  const Study s = load(header() +
                       "[[axis]]\nkey = \"disk.rpm\"\nvalues = [7200, 10000]\n"
                       "[[axis]]\nkey = \"disk.skew_deg\"\nvalues = [0.0, 6.65]\n"
                       "[[case]]\nwhere = { disk.rpm = 7200.0 }\nset = { suspension.preload_N = 0.02, steady.max_iterations = 60 }\n"
                       "[[case]]\nwhere = { disk.rpm = 10000, disk.skew_deg = 6.65 }\nset = { attitude.fh_m = 12e-9 }\n",
                       {"grid.nx=97"});
  ASSERT_EQ(ids(s), (std::vector<std::string>{"7200-0", "7200-6.65", "10000-0", "10000-6.65"}));
  // 7200 matches 7200.0 (the config reads both as the same real).
  EXPECT_EQ(texts(s.cases[1]), (std::vector<std::string>{"grid.nx=97", "disk.rpm=7200", "disk.skew_deg=6.65",
                                                         "suspension.preload_N=0.02", "steady.max_iterations=60"}));
  EXPECT_EQ(texts(s.cases[2]), (std::vector<std::string>{"grid.nx=97", "disk.rpm=10000", "disk.skew_deg=0.0"}));
  EXPECT_EQ(texts(s.cases[3]).back(), "attitude.fh_m=1.2e-08");
  EXPECT_TRUE(s.cases[2].settings[0].origin.file.empty());  // from the command line
}

TEST(StudyFile, StudyKeysAndSlurmResources) {
  const Study s = hdisim::study::load_study(
      write("t.toml", header("command = \"pressure\"\nthreads = 2\nthreads_key = \"\"\noutput_dir = \"o\"\n"
                             "metrics = [\"load_N\", \"grid[1]\"]\n") +
                          "[[axis]]\nkey = \"attitude.fh_m\"\nvalues = [10e-9, 12e-9]\n"
                          "[slurm]\npartition = \"short\"\nruntime_min = 5\nstatus_checks_per_s = 1\n"
                          "[plot]\nsignals = [\"fh_min_m\", \"z_m\"]\n"),
      {}, "elsewhere");
  EXPECT_EQ(s.command, "pressure");
  EXPECT_EQ(s.threads, 2);
  EXPECT_EQ(s.threads_key, "");
  EXPECT_EQ(s.output_dir, fs::path("elsewhere"));  // -o wins over output_dir
  EXPECT_EQ(s.metrics, (std::vector<std::string>{"load_N", "grid[1]"}));
  EXPECT_EQ(s.slurm.partition, "short");
  EXPECT_EQ(s.slurm.runtime_min, 5);
  EXPECT_EQ(s.slurm.mem_mb, 1000);
  EXPECT_DOUBLE_EQ(s.slurm.status_checks_per_s, 1.0);
  EXPECT_EQ(s.plot_signals, (std::vector<std::string>{"fh_min_m", "z_m"}));
  EXPECT_EQ(ids(s), (std::vector<std::string>{"1e-08", "1.2e-08"}));
  // "auto" picks the solver's thread count key only when this hdisim declares one.
  EXPECT_TRUE(load(header() + "[[axis]]\nkey = \"grid.nx\"\nvalues = [65]\n").threads_key.empty() ||
              load(header() + "[[axis]]\nkey = \"grid.nx\"\nvalues = [65]\n").threads_key == "solver.threads");
}

// A dotted key's position is that of its last part (`nx` of grid.nx): the line is
// the one to fix either way.
TEST(StudyFile, MalformedStudiesNameTheLine) {
  const std::string axis = "[[axis]]\nkey = \"grid.nx\"\nvalues = [65, 97]\n";
  EXPECT_EQ(failure(header("comand = \"run\"\n") + axis),
            "s.toml:3:1: error: [study] unknown key 'comand'; did you mean 'command'? valid keys: base, combine, "
            "command, metrics, output_dir, threads, threads_key");
  EXPECT_EQ(failure(header("command = \"transient\"\n") + axis),
            "s.toml:3:11: error: [study] command: expected one of {steady, pressure, run}, got \"transient\"");
  EXPECT_EQ(failure("[study]\ncommand = \"steady\"\n" + axis),
            "s.toml:1:1: error: [study] missing required key 'base' (a string: The base config (TOML), relative to "
            "the study file; every case is it plus overrides.)");
  EXPECT_EQ(failure("[study]\nbase = \"nothere.toml\"\n" + axis).substr(0, 44),
            "s.toml:2:8: error: [study] base: no config f");
  EXPECT_EQ(failure(header() + "[axes]\nkey = 1\n"),
            "s.toml:3:2: error: unknown section [axes]; did you mean [axis]? valid sections of a study: axis, case, "
            "plot, set, slurm, study");
  EXPECT_EQ(failure(header()), "s.toml: error: a study needs at least one [[axis]] (key and values)");
  EXPECT_EQ(failure(header() + "[axis]\nkey = \"grid.nx\"\n"),
            "s.toml:3:1: error: [axis] must be an array of tables: write each one as [[axis]]");
  EXPECT_EQ(failure(header() + "[[axis]]\nkey = \"nx\"\nvalues = [1]\n"),
            "s.toml:4:7: error: [[axis]] key: expected SECTION.KEY (a config section and one of its keys, e.g. "
            "\"grid.nx\"; KIND.MODEL.KEY for one model's parameter), got \"nx\"");
  EXPECT_EQ(failure(header() + "[[axis]]\nkey = \"grid.nx\"\nvalues = []\n"),
            "s.toml:5:10: error: [[axis]] grid.nx: expected `values`, a non-empty array of the values it takes, got "
            "array []");
  EXPECT_EQ(failure(header() + "[[axis]]\nkey = \"grid.nx\"\nvalues = [65, 65.0]\n"),
            "s.toml:5:15: error: [[axis]] grid.nx values: 65.0 is given twice (values 1 and 2)");
  EXPECT_EQ(failure(header() + "[[axis]]\nkey = \"grid.nx\"\nvalue = [65]\n"),
            "s.toml:5:1: error: [[axis]] unknown key 'value'; did you mean 'values'? valid keys: key, labels, values");
  EXPECT_EQ(failure(header() + "[[axis]]\nkey = \"slider.abs\"\nvalues = [\"a/x.toml\", \"b/x.toml\"]\n"),
            "s.toml:5:23: error: [[axis]] slider.abs: values \"a/x.toml\" and \"b/x.toml\" would share the label 'x' "
            "(case folders and legends); give the axis `labels`");
  EXPECT_EQ(failure(header() + "[[axis]]\nkey = \"grid.nx\"\nvalues = [65]\nlabels = [\"a/b\"]\n"),
            "s.toml:6:11: error: [[axis]] grid.nx labels: 'a/b' cannot name a folder: use letters, digits and . _ + -");
  EXPECT_EQ(failure(header("combine = \"zip\"\n") + axis + "[[axis]]\nkey = \"grid.ny\"\nvalues = [65]\n"),
            "s.toml:9:11: error: [[axis]] grid.ny: combine = \"zip\" needs every axis to have as many values as the "
            "first (2), this one has 1");
  EXPECT_EQ(failure(header() + axis + "[[axis]]\nkey = [\"grid.ny\", \"grid.nx\"]\nvalues = [65]\n"),
            "s.toml:7:7: error: [[axis]] key grid.nx is already an axis (s.toml:4:7)");
  EXPECT_EQ(failure(header("metrics = [\"signals.x_m.peaks[a]\"]\n") + axis),
            "s.toml:3:12: error: [study] metrics: 'signals.x_m.peaks[a]' is not a metric path: names joined by '.' "
            "with [n] for list entries, e.g. fh_min_m, signals.off_track_m.peak_to_peak, signals.x_m.peaks[0].f_Hz");
  EXPECT_EQ(failure(header() + axis + "[plot]\nsignals = [\"fh_min_m\", \"z m\"]\n"),
            "s.toml:7:24: error: [plot] signals: 'z m' is not a column name of history.csv (e.g. fh_min_m)");
  EXPECT_EQ(failure(header() + "[set]\ngrid.nx = 97\n" + axis),
            "s.toml:4:6: error: [set] grid.nx is an axis of this study (s.toml:6:7): its values come from the axis");
  EXPECT_EQ(failure(header() + axis, false, {"grid.nx=97"}),
            "--set grid.nx=97: error: grid.nx is an axis of this study (s.toml:4:7): its values come from the axis");
  EXPECT_EQ(failure(header() + "[set]\nnx = 97\n" + axis),
            "s.toml:4:1: error: [set] 'nx': expected SECTION.KEY = value (a config section and one of its keys, or "
            "KIND.MODEL.KEY for a parameter of one model of a plugin section), got integer 97");
  EXPECT_EQ(failure(header() + "[set]\ngrid.x.nx = 97\n" + axis),
            "s.toml:4:6: error: [set] grid.x: expected SECTION.KEY = value (a config section and one of its keys, or "
            "KIND.MODEL.KEY for a parameter of one model of a plugin section), got a deeper table");
  EXPECT_EQ(failure(header() + axis + "[[case]]\nwhere = { grid.ny = 65 }\nset = { disk.rpm = 1.0 }\n"),
            "s.toml:7:16: error: [[case]] where: grid.ny is not an axis of this study; did you mean 'grid.nx'? axes: "
            "grid.nx");
  EXPECT_EQ(failure(header() + axis + "[[case]]\nwhere = { grid.nx = 66 }\nset = { disk.rpm = 1.0 }\n"),
            "s.toml:7:21: error: [[case]] where: grid.nx never takes the value 66; its values: 65, 97");
  EXPECT_EQ(failure(header() + axis + "[[case]]\nwhere = { grid.nx = 65 }\n"),
            "s.toml:6:1: error: [[case]] missing required key 'set' (a [[case]] sets `set` in the cases whose axis "
            "values match `where`)");
  EXPECT_EQ(failure(header() + axis + "[[case]]\nwhere = { grid.nx = 65 }\nset = { grid.nx = 1 }\n"),
            "s.toml:8:14: error: [[case]] set: grid.nx is an axis of this study (s.toml:4:7): its values come from "
            "the axis");
  EXPECT_EQ(failure(header() + "[[axis]]\nkey = \"grid.nx\"\nvalues = [65, 97\n").substr(0, 36),
            "s.toml:5:18: error: malformed TOML: ");
}

TEST(StudyFile, CaseConfigErrorsAreTheCheckersMessagesAtTheStudyLine) {
  // An axis key that is not a config key, a value out of range: the message `hdisim
  // check` gives for the same --set, placed at the value in the study file.
  EXPECT_EQ(failure(header() + "[[axis]]\nkey = \"grid.nxx\"\nvalues = [65, 97]\n", true),
            "s.toml:5:11: error: [grid] unknown key 'nxx'; did you mean 'nx'? valid keys: align_features, edge_spacing_m, "
            "edge_x_m, feature_ratio, growth_ratio, max_spacing_ratio, nx, ny, refine_features, refine_x_factor, "
            "refine_x_m, refine_y_factor, refine_y_m, squeeze_frequency_Hz");
  EXPECT_EQ(failure(header() + "[[axis]]\nkey = \"grid.nx\"\nvalues = [65,\n  2]\n", true),
            "s.toml:6:3: error: [grid] nx: expected a value >= 5, got 2");
  EXPECT_EQ(failure(header() + "[[axis]]\nkey = \"grid.nx\"\nvalues = [65]\n"
                               "[[case]]\nwhere = { grid.nx = 65 }\nset = { slip.cutof_m = 1e-9 }\n",
                    true),
            "s.toml:8:14: error: [slip] unknown key 'cutof_m'; did you mean 'cutoff_m'? valid keys: blend_m, "
            "cutoff_m, model");
  EXPECT_EQ(failure(header() + "[set]\nslpi.model = \"x\"\n[[axis]]\nkey = \"grid.nx\"\nvalues = [65]\n", true)
                .substr(0, 57),
            "s.toml:4:6: error: unknown section [slpi]; did you mean [");
  // A problem in the base config that a case's value exposes: reported in the base
  // config, with a note naming the case. (Unused, the same table is a warning only.)
  const fs::path base = write("base.toml", "[slip]\nmodel = \"first_order\"\n[slip.fk_wu_bogy]\ncutoff_m = -1e-9\n");
  const std::string own_base = "[study]\nbase = \"" + base.string() + "\"\n";
  EXPECT_EQ(failure(own_base + "[[axis]]\nkey = \"slip.model\"\nvalues = [\"first_order\", \"fk_wu_bogy\"]\n", true),
            "base.toml:4:12: error: [slip.fk_wu_bogy] cutoff_m: expected a value > 0, got -1e-09\n"
            "s.toml:5:26: note: in case 'fk_wu_bogy' (slip.model = \"fk_wu_bogy\")");
  // The shipped config swaps every slip law (its FK / Wu-Bogy cutoff is that model's own).
  const Study laws = load(header() + "[[axis]]\nkey = \"slip.model\"\nvalues = [\"first_order\", \"fukui_kaneko\"]\n"
                                     "[set]\nslip.fk_wu_bogy.cutoff_m = 0.25e-9\n");
  hdisim::PluginRegistry registry;
  registry.scan(HDISIM_PLUGIN_DIR);
  EXPECT_NO_THROW(hdisim::study::check_cases(laws, registry));
  EXPECT_EQ(texts(laws.cases[0]).front(), "slip.fk_wu_bogy.cutoff_m=2.5e-10");
  // What only building the case finds (a missing ABS file), with the same note.
  const std::string abs = failure(header() + "[[axis]]\nkey = \"slider.abs\"\nvalues = [\"abs/none.toml\"]\n", true);
  EXPECT_NE(abs.find("s.toml:5:11: error: [slider] abs: cannot read the ABS geometry file '"),
            std::string::npos)
      << abs;
  EXPECT_NE(abs.find("abs/none.toml': no such file\ns.toml:5:11: note: in case 'none' (slider.abs "
                     "= \"abs/none.toml\")"),
            std::string::npos)
      << abs;
}

TEST(StudyFile, MetricPaths) {
  using hdisim::study::metric_path_problem;
  for (const char* ok : {"fh_min_m", "signals.off_track_m.peak_to_peak", "signals.x_m.peaks[0].f_Hz", "grid[1]"})
    EXPECT_EQ(metric_path_problem(ok), "") << ok;
  for (const char* bad : {"", ".a", "a.", "a[0", "a[-1]", "a..b", "a b", "1a"})
    EXPECT_NE(metric_path_problem(bad), "") << bad;
  EXPECT_EQ(hdisim::study::result_file("run"), "summary.json");
  EXPECT_EQ(hdisim::study::result_file("steady"), "steady.json");
}

}  // namespace

namespace {

// The config loader's side of it: an override written in another file carries that
// file's position in the ConfigError, for editors that jump to it.
TEST(StudyFile, OverrideOriginsReachTheConfigError) {
  hdisim::PluginRegistry registry;
  registry.scan(HDISIM_PLUGIN_DIR);
  try {
    hdisim::load_config(hdisim::run_schema(), kBase, {"grid.nx=97", "grid.ny=2"}, registry, {{}, {"study.toml", 12, 5}});
    ADD_FAILURE() << "accepted grid.ny=2";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "study.toml:12:5: error: [grid] ny: expected a value >= 5, got 2");
    EXPECT_EQ(e.file(), "study.toml");
    EXPECT_EQ(e.line(), 12);
    EXPECT_EQ(e.column(), 5);
    EXPECT_EQ(e.key(), "grid.ny");
  }
  // Without an origin an override is still named by its --set.
  try {
    hdisim::load_config(hdisim::run_schema(), kBase, {"grid.nx=2"}, registry, {{}});
    ADD_FAILURE() << "accepted grid.nx=2";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "--set grid.nx=2: error: [grid] nx: expected a value >= 5, got 2");
    EXPECT_EQ(e.line(), 0);
  }
}

}  // namespace

namespace {

// docs/studies.md documents every declared key of [study] and [slurm] with its default.
TEST(StudyFile, DocsListEveryStudyAndSlurmKey) {
  std::ifstream in(std::string(HDISIM_SOURCE_DIR) + "/docs/studies.md");
  std::stringstream docs;
  docs << in.rdbuf();
  for (const auto& list : {hdisim::study::study_params(), hdisim::study::slurm_params()})
    for (const auto& spec : list.specs()) {
      const std::string def = spec.default_value ? hdisim::value_text(*spec.default_value) : "required";
      EXPECT_NE(docs.str().find("| `" + spec.name + "` | " + (spec.default_value ? "`" + def + "`" : def) + " |"),
                std::string::npos)
          << spec.name << " (default " << def << ") is not in docs/studies.md";
    }
}

}  // namespace

namespace {

// A key set twice (in [set], then in a [[case]]) holds the second value, and a bad
// value is reported where that one was written.
TEST(StudyFile, TheLastOverrideOfAKeyIsTheOneNamed) {
  EXPECT_EQ(failure(header() + "[set]\ngrid.ny = 81\n[[axis]]\nkey = \"grid.nx\"\nvalues = [65]\n"
                               "[[case]]\nwhere = { grid.nx = 65 }\nset = { grid.ny = 3 }\n",
                    true),
            "s.toml:10:14: error: [grid] ny: expected a value >= 5, got 3");
}

}  // namespace
