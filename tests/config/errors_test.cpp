// The system shall refuse every invalid config with one message naming the file,
// line and column (or the --set override), the key, what was expected and the valid
// choices, with a did-you-mean for near misses.
#include "config_test_support.hpp"

using config_test::failure;

namespace {
const std::string kSections =
    "adhesion, air, attitude, contact, disk, disk_profile, dynamics, friction, grid, modes, output, plugins, shear, "
    "slider, slip, solver, steady, suspension";
}

TEST(ConfigErrors, UnknownSection) {
  const auto f = failure("[air]\npressure_Pa = 1e5\n\n[slpi]\nmodel = \"x\"\n");
  EXPECT_EQ(f.message, "run.toml:4:2: error: unknown section [slpi]; did you mean [slip]? valid sections: " + kSections);
  EXPECT_EQ(f.line, 4);
  EXPECT_EQ(f.column, 2);
  EXPECT_EQ(f.key, "slpi");
  EXPECT_EQ(failure("\n\ntitle = \"a run\"\n").message,
            "run.toml:3:1: error: unknown section [title]; valid sections: " + kSections);
}

TEST(ConfigErrors, UnknownKeyInFrameworkSection) {
  const auto f = failure("[air]\n  presure_Pa = 1e5\n");
  EXPECT_EQ(f.message,
            "run.toml:2:3: error: [air] unknown key 'presure_Pa'; did you mean 'pressure_Pa'? valid keys: "
            "mean_free_path_m, pressure_Pa, viscosity_Pa_s");
  EXPECT_EQ(f.line, 2);
  EXPECT_EQ(f.key, "air.presure_Pa");
  EXPECT_EQ(failure("[air]\nhumidity = 0.5\n").message,
            "run.toml:2:1: error: [air] unknown key 'humidity'; valid keys: mean_free_path_m, pressure_Pa, "
            "viscosity_Pa_s");
}

TEST(ConfigErrors, UnknownKeyInPluginSection) {
  const auto f = failure("[slip]\nmodel = \"fixture_linear\"\nscael = 3\n");
  EXPECT_EQ(f.message,
            "run.toml:3:1: error: [slip] unknown key 'scael'; did you mean 'scale'? valid keys: mode, model, order, "
            "report_spacing, scale");
  EXPECT_EQ(f.line, 3);
}

TEST(ConfigErrors, WrongType) {
  auto f = failure("[air]\npressure_Pa = \"high\"\n");
  EXPECT_EQ(f.message, "run.toml:2:15: error: [air] pressure_Pa: expected a real, got string \"high\"");
  EXPECT_EQ(f.line, 2);
  EXPECT_EQ(f.column, 15);
  const std::string slip = "[slip]\nmodel = \"fixture_linear\"\n";
  f = failure(slip + "order = 1.5\n");
  EXPECT_EQ(f.message, "run.toml:3:9: error: [slip] order: expected an integer, got real 1.5");
  EXPECT_EQ(f.line, 3);
  EXPECT_EQ(failure(slip + "report_spacing = 1\n").message,
            "run.toml:3:18: error: [slip] report_spacing: expected a boolean, got integer 1");
  EXPECT_EQ(failure("[contact]\nmodel = \"fixture_penalty\"\nstiffness_Pa_m = 1e12\nbands_m = [1, \"a\"]\n").message,
            "run.toml:4:11: error: [contact] bands_m: expected an array of reals, got array [ 1, 'a' ]");
  EXPECT_EQ(failure("[output]\nplots = \"yes\"\n").message,
            "run.toml:2:9: error: [output] plots: expected a boolean, got string \"yes\"");
}

TEST(ConfigErrors, OutOfRange) {
  auto f = failure("[air]\n\npressure_Pa = -5\n");
  EXPECT_EQ(f.message, "run.toml:3:15: error: [air] pressure_Pa: expected a value > 0, got -5");
  EXPECT_EQ(f.line, 3);
  EXPECT_EQ(failure("[attitude]\npitch_rad = 0.5\n").message,
            "run.toml:2:13: error: [attitude] pitch_rad: expected a value in [-0.01, 0.01], got 0.5");
  EXPECT_EQ(failure("[slip]\nmodel = \"fixture_linear\"\norder = 4\n").message,
            "run.toml:3:9: error: [slip] order: expected a value in [1, 3], got 4");
  EXPECT_EQ(failure("[contact]\nmodel = \"fixture_penalty\"\nstiffness_Pa_m = 1\nbands_m = [0.1, -2]\n").message,
            "run.toml:4:11: error: [contact] bands_m: expected every entry >= 0, got -2");
  EXPECT_EQ(failure("[air]\nviscosity_Pa_s = nan\n").message,
            "run.toml:2:18: error: [air] viscosity_Pa_s: expected a finite number, got nan");
}

TEST(ConfigErrors, UnknownPluginName) {
  auto f = failure("[slip]\nmodel = \"fixture_lnear\"\n");
  EXPECT_EQ(f.message,
            "run.toml:2:9: error: [slip] unknown slip model 'fixture_lnear'; did you mean 'fixture_linear'? valid "
            "slip models: fixture_linear");
  EXPECT_EQ(f.line, 2);
  EXPECT_EQ(f.key, "slip.model");
  EXPECT_EQ(failure("[contact]\nmodel = \"hertz\"\n").message,
            "run.toml:2:9: error: [contact] unknown contact model 'hertz'; valid contact models: fixture_penalty "
            "(or \"none\")");
  // With no plugin of the kind at all, the message says where it looked.
  EXPECT_EQ(failure("[adhesion]\nmodel = \"dmt\"\n").message,
            "run.toml:2:9: error: [adhesion] unknown adhesion model 'dmt'; valid adhesion models: (none) (or "
            "\"none\"); plugin folders searched: " + config_test::kFixturePlugins.string());
  EXPECT_EQ(failure("[slip]\nmodel = 3\n").message,
            "run.toml:2:9: error: [slip] model: expected a string naming a slip model, got integer 3");
  EXPECT_EQ(failure("[slip]\nmodel = \"none\"\n").message,
            "run.toml:2:9: error: [slip] unknown slip model 'none'; valid slip models: fixture_linear");
}

TEST(ConfigErrors, MissingRequiredKey) {
  auto f = failure("[air]\n\n[contact]\nmodel = \"fixture_penalty\"\n");
  EXPECT_EQ(f.message,
            "run.toml:3:1: error: [contact] missing required key 'stiffness_Pa_m' (a real in Pa/m: Penalty "
            "stiffness (required).)");
  EXPECT_EQ(f.line, 3);
  EXPECT_EQ(f.key, "contact");
  EXPECT_EQ(failure("[contact]\nstiffness_Pa_m = 1\n").message,
            "run.toml:1:1: error: [contact] missing required key 'model'; valid contact models: fixture_penalty "
            "(or \"none\")");
}

TEST(ConfigErrors, MalformedToml) {
  auto f = failure("[air]\npressure_Pa = = 3\n");
  EXPECT_EQ(f.message.rfind("run.toml:2:15: error: malformed TOML: ", 0), 0u) << f.message;
  EXPECT_EQ(f.line, 2);
  f = failure("[air]\npressure_Pa = 1\npressure_Pa = 2\n");
  EXPECT_EQ(f.message.rfind("run.toml:3:15: error: malformed TOML: ", 0), 0u) << f.message;
  EXPECT_NE(f.message.find("pressure_Pa"), std::string::npos) << f.message;
}

TEST(ConfigErrors, WrongStringChoice) {
  auto f = failure("[slip]\nmodel = \"fixture_linear\"\nmode = \"dubbled\"\n");
  EXPECT_EQ(f.message,
            "run.toml:3:8: error: [slip] mode: expected one of {plain, doubled}, got \"dubbled\"; did you mean "
            "'doubled'?");
  EXPECT_EQ(f.line, 3);
}

TEST(ConfigErrors, SectionThatIsNotATable) {
  EXPECT_EQ(failure("air = 3\n").message, "run.toml:1:7: error: [air] must be a table, got integer 3");
}

TEST(ConfigErrors, KeysWithModelNone) {
  EXPECT_EQ(failure("[contact]\nmodel = \"none\"\nstiffness_Pa_m = 1\n").message,
            "run.toml:3:1: error: [contact] key 'stiffness_Pa_m' has no effect with model = \"none\"; remove it or "
            "choose a contact model");
  // Turning a configured model off from the command line takes its keys with it, so
  // a study or a quick check can switch a physics off without editing the file.
  const hdisim::RunConfig off = config_test::load("[contact]\nmodel = \"fixture_penalty\"\nstiffness_Pa_m = 1e12\n", {"contact.model=none"});
  EXPECT_EQ(off.plugin("contact"), nullptr);
  // Setting a key of the file's model after turning it off is still an error.
  EXPECT_EQ(failure("[contact]\nmodel = \"fixture_penalty\"\n", {"contact.model=none", "contact.stiffness_Pa_m=1"}).message,
            "--set contact.stiffness_Pa_m=1: error: [contact] key 'stiffness_Pa_m' has no effect with model = \"none\"; "
            "remove it or choose a contact model");
}

TEST(ConfigErrors, FirstErrorInTheFileIsReported) {
  EXPECT_EQ(failure("[disk]\nrpm = -1\n[air]\npressure_Pa = -1\n").line, 2);
  EXPECT_EQ(failure("[air]\npressure_Pa = -1\n[disk]\nrpm = -1\n").line, 2);
  EXPECT_EQ(failure("[air]\npressure_Pa = 1\n[slpi]\n[disk]\nrpm = -1\n").line, 3);
}

TEST(ConfigErrors, OverrideErrorsNameTheOverride) {
  const std::string slip = "[slip]\nmodel = \"fixture_linear\"\n";
  auto f = failure(slip, {"slip.scale=abc"});
  EXPECT_EQ(f.message, "--set slip.scale=abc: error: [slip] scale: expected a real, got string \"abc\"");
  EXPECT_EQ(f.line, 0);
  EXPECT_EQ(f.key, "slip.scale");
  EXPECT_EQ(failure(slip, {"slip.scal=1"}).message,
            "--set slip.scal=1: error: [slip] unknown key 'scal'; did you mean 'scale'? valid keys: mode, model, "
            "order, report_spacing, scale");
  EXPECT_EQ(failure("", {"slpi.model=x"}).message,
            "--set slpi.model=x: error: unknown section [slpi]; did you mean [slip]? valid sections: " + kSections);
  EXPECT_EQ(failure("", {"disk.rpm=-3"}).message,
            "--set disk.rpm=-3: error: [disk] rpm: expected a value > 0, got -3");
  EXPECT_EQ(failure("", {"slip.model=fixture_lnear"}).message,
            "--set slip.model=fixture_lnear: error: [slip] unknown slip model 'fixture_lnear'; did you mean "
            "'fixture_linear'? valid slip models: fixture_linear");
  const std::string forms =
      "expected SECTION.KEY=VALUE (or KIND.MODEL.KEY=VALUE for a parameter of one model of a plugin section)";
  EXPECT_EQ(failure("", {"rpm=3"}).message, "--set rpm=3: error: " + forms);
  EXPECT_EQ(failure("", {"disk.rpm"}).message, "--set disk.rpm: error: " + forms);
  EXPECT_EQ(failure("", {"a.b.c=1"}).message,
            "--set a.b.c=1: error: " + forms +
                ", got 'a.b.c'; [a] is not a plugin section (slip, suspension, contact, adhesion, friction, disk_profile)");
  EXPECT_EQ(failure("", {"slip.a.b.c=1"}).message, "--set slip.a.b.c=1: error: " + forms + ", got 'slip.a.b.c'");
  EXPECT_EQ(failure("", {"slip..c=1"}).message, "--set slip..c=1: error: " + forms + ", got 'slip..c'");
  f = failure("", {"grid.refine_x_m=[1,"});
  EXPECT_EQ(f.message.rfind("--set grid.refine_x_m=[1,: error: malformed TOML value '[1,': ", 0), 0u) << f.message;
  EXPECT_EQ(failure("air = 3\n", {"air.pressure_Pa=1"}).message,
            "--set air.pressure_Pa=1: error: [air] is not a table in the config (it is integer 3)");
  // A section the override created is named by it too, e.g. a missing required key.
  EXPECT_EQ(failure("", {"contact.model=fixture_penalty"}).message,
            "--set contact.model=fixture_penalty: error: [contact] missing required key 'stiffness_Pa_m' (a real "
            "in Pa/m: Penalty stiffness (required).)");
}
