// The system shall fill every framework section with its defaults, hand each chosen
// plugin its validated parameters with defaults filled, apply --set overrides before
// validation, and read paths relative to the config file.
#include <fstream>

#include "config_test_support.hpp"
#include "hdisim/config/schema.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace fs = std::filesystem;
using config_test::load;

TEST(ConfigValues, EveryFrameworkSectionHasDefaultsEvenWhenAbsent) {
  const auto c = load("");
  for (const auto& s : hdisim::run_schema().sections) {
    const auto& params = c.section(s.name);
    const hdisim::ParamList declared = s.params();
    ASSERT_FALSE(declared.specs().empty()) << s.name;
    for (const auto& spec : declared.specs()) EXPECT_TRUE(params.has(spec.name)) << s.name << "." << spec.name;
    EXPECT_EQ(params.values().size(), declared.specs().size()) << s.name;
  }
  EXPECT_EQ(c.section("air").real("pressure_Pa"), 101325.0);
  EXPECT_EQ(c.section("output").string("dir"), "");  // each command's own folder (results/result_dir.hpp)
  EXPECT_EQ(c.sections.size(), hdisim::run_schema().sections.size());
  EXPECT_TRUE(c.path.empty());
}

TEST(ConfigValues, GivenValuesReplaceDefaultsAndIntegersAreReals) {
  const auto c = load("[air]\npressure_Pa = 100000\n[disk]\nrpm = 7200.5\n");
  EXPECT_EQ(c.section("air").real("pressure_Pa"), 1e5);
  EXPECT_TRUE(std::holds_alternative<double>(c.section("air").values().at("pressure_Pa")));
  EXPECT_EQ(c.section("disk").real("rpm"), 7200.5);
  EXPECT_EQ(c.section("disk").real("radius_m"), 22.9e-3);
}

TEST(ConfigValues, UnknownSectionNameThrowsOutOfRange) {
  const auto c = load("");
  try {
    c.section("airr");
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_EQ(std::string(e.what()),
              "config has no section [airr]; did you mean [air]? framework sections: air, attitude, disk, "
              "dynamics, grid, modes, output, shear, slider, solver, steady");
  }
}

TEST(ConfigValues, PluginChoiceHasValidatedParametersWithDefaults) {
  const auto c = load("[slip]\nmodel = \"fixture_linear\"\nscale = 2\nmode = \"doubled\"\n");
  const auto* slip = c.plugin("slip");
  ASSERT_NE(slip, nullptr);
  EXPECT_EQ(slip->name, "fixture_linear");
  EXPECT_EQ(slip->kind, "slip");
  EXPECT_EQ(slip->params.real("scale"), 2.0);
  EXPECT_EQ(slip->params.string("mode"), "doubled");
  EXPECT_EQ(slip->params.integer("order"), 1);
  EXPECT_FALSE(slip->params.boolean("report_spacing"));
  EXPECT_EQ(slip->params.values().size(), 4u);
  EXPECT_FALSE(slip->params.has("model"));
}

TEST(ConfigValues, AbsentPluginSectionsAreOffOrTheirDefault) {
  // The fixture registry has neither fukui_kaneko nor linear: the defaults are not
  // loaded, so slip and suspension are off, like every optional kind.
  auto c = load("");
  for (const char* kind : {"slip", "suspension", "contact", "adhesion", "friction", "disk_profile"})
    EXPECT_EQ(c.plugin(kind), nullptr) << kind;
  // With the built-in folder, the default suspension (plugins/suspension/linear) is chosen.
  auto registry = config_test::fixtures();
  registry.scan(hdisim::builtin_plugin_dir());
  c = hdisim::load_config_text(hdisim::run_schema(), "", "run.toml", {}, registry);
  ASSERT_NE(c.plugin("suspension"), nullptr);
  EXPECT_EQ(c.plugin("suspension")->name, "linear");
  EXPECT_EQ(c.plugin("suspension")->params.real("preload_N"), 0.0147);
  EXPECT_EQ(c.plugin("contact"), nullptr);
}

TEST(ConfigValues, ModelNoneTurnsOptionalPhysicsOff) {
  const auto c = load("[contact]\nmodel = \"none\"\n");
  EXPECT_EQ(c.plugin("contact"), nullptr);
}

TEST(ConfigValues, OverridesReplaceFileValuesBeforeValidation) {
  // The file's value is out of range; the override replaces it, so the config is valid.
  const auto c = load("[air]\npressure_Pa = -1\n[slip]\nmodel = \"fixture_linear\"\n",
                      {"air.pressure_Pa=2e5", "slip.mode=doubled", "slip.order=2", "output.dir=\"123\"",
                       "grid.refine_x_m=[1e-4, 2e-4]", "output.plots=false"});
  EXPECT_EQ(c.section("air").real("pressure_Pa"), 2e5);
  EXPECT_EQ(c.plugin("slip")->params.string("mode"), "doubled");  // bare word: a string
  EXPECT_EQ(c.plugin("slip")->params.integer("order"), 2);
  EXPECT_EQ(c.section("output").string("dir"), "123");
  EXPECT_EQ(c.section("grid").reals("refine_x_m"), (std::vector<double>{1e-4, 2e-4}));
  EXPECT_FALSE(c.section("output").boolean("plots"));
  // The last override of a key wins.
  EXPECT_EQ(load("", {"disk.rpm=1", "disk.rpm=2"}).section("disk").real("rpm"), 2.0);
}

class ConfigFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(HDISIM_BINARY_DIR) / "tests" / "config_files" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "cases");
  }
  fs::path write(const std::string& text) {
    const fs::path file = dir_ / "cases" / "run.toml";
    std::ofstream(file) << text;
    return file;
  }
  fs::path dir_;
};

TEST_F(ConfigFile, SearchPathIsRelativeToTheConfigFile) {
  const fs::path rel = fs::relative(config_test::kFixturePlugins, dir_ / "cases");
  const fs::path file = write("[plugins]\nsearch_path = [\"" + rel.string() + "\"]\n\n[slip]\nmodel = \"fixture_linear\"\n");
  hdisim::PluginRegistry registry;
  const auto c = hdisim::load_config(hdisim::run_schema(), file, {}, registry);
  ASSERT_EQ(c.plugin_search_path.size(), 1u);
  EXPECT_TRUE(fs::equivalent(c.plugin_search_path[0], config_test::kFixturePlugins));
  EXPECT_EQ(c.plugin("slip")->name, "fixture_linear");
  EXPECT_EQ(c.path, file);
  EXPECT_EQ(c.resolve("geom/abs.toml"), dir_ / "cases" / "geom" / "abs.toml");
  EXPECT_EQ(c.resolve("/abs/x.toml"), fs::path("/abs/x.toml"));
}

TEST_F(ConfigFile, SearchPathErrorsPointAtTheEntry) {
  const fs::path file = write("[plugins]\nsearch_path = [\n  \"nope\",\n]\n");
  hdisim::PluginRegistry registry;
  try {
    hdisim::load_config(hdisim::run_schema(), file, {}, registry);
    FAIL() << "accepted";
  } catch (const hdisim::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ":3:3: error: [plugins] search_path: plugin folder '" +
                                         (dir_ / "cases" / "nope").string() + "' does not exist");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.file(), file.string());
  }
  EXPECT_EQ(config_test::failure("[plugins]\nsearch_path = \"dir\"\n").message,
            "run.toml:2:15: error: [plugins] search_path: expected an array of strings (folders), got string \"dir\"");
  EXPECT_EQ(config_test::failure("[plugins]\nsearch_paths = []\n").message,
            "run.toml:2:1: error: [plugins] unknown key 'search_paths'; did you mean 'search_path'? valid keys: "
            "search_path");
}

TEST_F(ConfigFile, UnreadableFileIsAnError) {
  hdisim::PluginRegistry registry;
  const fs::path missing = dir_ / "missing.toml";
  try {
    hdisim::load_config(hdisim::run_schema(), missing, {}, registry);
    FAIL() << "accepted";
  } catch (const hdisim::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), missing.string() + ": error: cannot read the config file: no such file");
  }
}
