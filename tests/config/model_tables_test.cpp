// The system shall hold the parameters of several models of one kind in one config
// (a sub-table per model) and select one with `--set KIND.model=NAME`; the models not
// selected are checked against their own plugin and reported as warnings only.
#include <gtest/gtest.h>

#include "hdisim/config/loader.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace {

hdisim::RunConfig load_builtin(const std::string& toml, const std::vector<std::string>& overrides = {}) {
  auto registry = hdisim::PluginRegistry::with_defaults();
  return hdisim::load_config_text(hdisim::run_schema(), toml, "run.toml", overrides, registry);
}

std::string error_of(const std::string& toml, const std::vector<std::string>& overrides = {}) {
  try {
    load_builtin(toml, overrides);
  } catch (const hdisim::ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}

const std::string kSlip =
    "[slip]\nmodel = \"fk_wu_bogy\"\n"
    "[slip.fk_wu_bogy]\ncutoff_m = 0.2e-9\n"
    "[slip.fukui_kaneko]\ntable = \"fit1990\"\n";

TEST(ModelTables, TheSelectedModelTakesItsSubTable) {
  const auto c = load_builtin(kSlip);
  ASSERT_NE(c.plugin("slip"), nullptr);
  EXPECT_EQ(c.plugin("slip")->name, "fk_wu_bogy");
  EXPECT_EQ(c.plugin("slip")->params.real("cutoff_m"), 0.2e-9);
  EXPECT_EQ(c.plugin("slip")->params.real("blend_m"), 0.0);  // default
  // Named as KIND.KEY by the code, wherever it was written.
  EXPECT_EQ(c.origin("slip.cutoff_m").text, "run.toml:4:12");
  EXPECT_TRUE(c.warnings.empty());
}

TEST(ModelTables, SetModelSwapsToAnotherModelsTable) {
  const auto c = load_builtin(kSlip, {"slip.model=fukui_kaneko"});
  EXPECT_EQ(c.plugin("slip")->name, "fukui_kaneko");
  EXPECT_EQ(c.plugin("slip")->params.string("table"), "fit1990");
  EXPECT_FALSE(c.plugin("slip")->params.has("cutoff_m"));
  EXPECT_TRUE(c.warnings.empty());
  // A model without parameters needs no table.
  EXPECT_EQ(load_builtin(kSlip, {"slip.model=first_order"}).plugin("slip")->name, "first_order");
}

TEST(ModelTables, FlatKeysBelongToTheModelTheFileNames) {
  // The flat form of one model: swapping the model leaves its keys to it.
  const std::string flat = "[contact]\nmodel = \"influence_coefficient\"\noffset_m = 1.2e-9\n";
  const auto ic = load_builtin(flat);
  EXPECT_EQ(ic.plugin("contact")->params.real("offset_m"), 1.2e-9);
  const auto gw = load_builtin(flat, {"contact.model=greenwood_williamson"});
  EXPECT_EQ(gw.plugin("contact")->name, "greenwood_williamson");
  EXPECT_EQ(gw.plugin("contact")->params.real("asperity_mean_height_m"), 0.0);
  EXPECT_TRUE(gw.warnings.empty());
  EXPECT_EQ(load_builtin(flat, {"contact.model=none"}).plugin("contact"), nullptr);
  // A flat key given by an override is the selected model's.
  const auto set = load_builtin(flat, {"contact.model=greenwood_williamson", "contact.asperity_mean_height_m=0.5e-9"});
  EXPECT_EQ(set.plugin("contact")->params.real("asperity_mean_height_m"), 0.5e-9);
  // A file naming no model: its flat keys are the model in use's.
  EXPECT_EQ(load_builtin("[slip]\ncutoff_m = 0.25e-9\n", {"slip.model=fk_wu_bogy"}).plugin("slip")->params.real("cutoff_m"),
            0.25e-9);
}

TEST(ModelTables, OverridesOfAModelsTableAndOfTheFlatKeysWin) {
  EXPECT_EQ(load_builtin(kSlip, {"slip.cutoff_m=0.1e-9"}).plugin("slip")->params.real("cutoff_m"), 0.1e-9);
  EXPECT_EQ(load_builtin(kSlip, {"slip.fk_wu_bogy.cutoff_m=0.15e-9"}).plugin("slip")->params.real("cutoff_m"), 0.15e-9);
  const auto c = load_builtin("[slip]\nmodel = \"fk_wu_bogy\"\ncutoff_m = 0.2e-9\n", {"slip.fk_wu_bogy.cutoff_m=0.15e-9"});
  EXPECT_EQ(c.plugin("slip")->params.real("cutoff_m"), 0.15e-9);
  EXPECT_EQ(c.origin("slip.cutoff_m").text, "--set slip.fk_wu_bogy.cutoff_m=0.15e-9");
  // A model's table created by an override, for a model then selected.
  EXPECT_EQ(load_builtin("", {"slip.fk_wu_bogy.cutoff_m=0.4e-9", "slip.model=fk_wu_bogy"}).plugin("slip")->params.real("cutoff_m"),
            0.4e-9);
}

TEST(ModelTables, UnusedModelsAreCheckedAsWarnings) {
  const std::string toml = kSlip + "[slip.second_order]\nfactor = 2\n[slip.fk_wu_bgy]\ncutoff_m = 1e-9\n";
  const auto c = load_builtin(toml);
  EXPECT_EQ(c.plugin("slip")->name, "fk_wu_bogy");
  ASSERT_EQ(c.warnings.size(), 2u);
  EXPECT_EQ(c.warnings[0],
            "run.toml:9:7: warning: [slip.fk_wu_bgy] no slip model 'fk_wu_bgy' is loaded, so its parameters are not "
            "checked; did you mean 'fk_wu_bogy'? valid slip models: continuum, first_order, fk_wu_bogy, fukui_kaneko, "
            "second_order, wu_bogy_first, wu_bogy_second (not used: the slip model is \"fk_wu_bogy\")");
  EXPECT_EQ(c.warnings[1],
            "run.toml:8:1: warning: [slip.second_order] unknown key 'factor'; it has no parameters (not used: the slip "
            "model is \"fk_wu_bogy\")");
  EXPECT_EQ(load_builtin(kSlip, {"slip.fukui_kaneko.table=exakt"}).warnings.at(0),
            "--set slip.fukui_kaneko.table=exakt: warning: [slip.fukui_kaneko] table: expected one of {exact, "
            "fit1990}, got \"exakt\"; did you mean 'exact'? (not used: the slip model is \"fk_wu_bogy\")");
  // The same problem in the model in use is an error.
  EXPECT_EQ(error_of(toml, {"slip.model=second_order"}),
            "run.toml:8:1: error: [slip.second_order] unknown key 'factor'; it has no parameters");
  // A flat key of the file's model, now unused, is checked against that model.
  EXPECT_EQ(load_builtin("[slip]\nmodel = \"fk_wu_bogy\"\ncutoff_m = -1\n", {"slip.model=first_order"}).warnings.at(0),
            "run.toml:3:12: warning: [slip] cutoff_m: expected a value > 0, got -1 (not used: the slip model is "
            "\"first_order\")");
  // A required key missing from an unused model's table.
  EXPECT_EQ(load_builtin("[disk_profile.track_file]\nscale = 2.0\n").warnings.at(0),
            "run.toml:1:1: warning: [disk_profile.track_file] missing required key 'file' (a string in path: Track "
            "CSV with the header s_m,z_m: down-track position (strictly increasing) and disk height, metres; lines "
            "starting with # are comments. A relative path is read from the config file's folder.) (not used: the "
            "disk profile is \"none\")");
}

TEST(ModelTables, OnlyModelsTablesLeaveTheKindAtItsDefault) {
  const auto c = load_builtin("[contact.greenwood_williamson]\nasperity_mean_height_m = 1e-9\n[slip.fk_wu_bogy]\ncutoff_m = 1e-10\n");
  EXPECT_EQ(c.plugin("contact"), nullptr);
  EXPECT_EQ(c.plugin("slip")->name, "fukui_kaneko");
  EXPECT_TRUE(c.warnings.empty());
}

TEST(ModelTables, AmbiguousOrMisplacedParametersAreErrors) {
  EXPECT_EQ(error_of("[slip]\nmodel = \"fk_wu_bogy\"\ncutoff_m = 0.2e-9\n[slip.fk_wu_bogy]\ncutoff_m = 0.3e-9\n"),
            "run.toml:5:1: error: [slip.fk_wu_bogy] cutoff_m is given twice, also as slip.cutoff_m at run.toml:3:12; "
            "keep one");
  EXPECT_EQ(error_of("[slip]\nmodel = \"first_order\"\ncutoff_m = 1e-9\n"),
            "run.toml:3:1: error: [slip] unknown key 'cutoff_m' for model \"first_order\"; valid keys: model; "
            "'cutoff_m' is a parameter of fk_wu_bogy: give it in [slip.fk_wu_bogy] to keep it for that model");
  EXPECT_EQ(error_of("", {"slip.model=first_order", "slip.cutoff_m=1e-9"}),
            "--set slip.cutoff_m=1e-9: error: [slip] unknown key 'cutoff_m' for model \"first_order\"; valid keys: "
            "model; 'cutoff_m' is a parameter of fk_wu_bogy: give it in [slip.fk_wu_bogy] to keep it for that model");
}

}  // namespace
