// The system shall read each plugin's metadata and parameter declarations, create
// objects of the requested interface only, complete and check their parameters, and
// name the valid plugins when asked for an unknown one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "hdisim/contact_model.hpp"
#include "hdisim/plugin/registry.hpp"
#include "plugin_test_support.hpp"
#include "hdisim/slip_model.hpp"
#include "hdisim/suspension_model.hpp"

namespace fs = std::filesystem;
using hdisim::Params;
using hdisim::PluginError;
using hdisim::PluginRegistry;
using hdisim::SlipModel;

namespace {

const fs::path kGood = fs::path(HDISIM_TEST_PLUGIN_DIR) / "good";

using plugin_test::error_of;

PluginRegistry fixtures() {
  PluginRegistry r;
  r.scan(kGood);
  return r;
}

double qbar(const SlipModel& m, double d) {
  double q = 0, h = 1e-8;
  m.flow_factor(std::span(&d, 1), std::span(&h, 1), std::span(&q, 1), {});
  return q;
}

}  // namespace

TEST(PluginRegistry, ReadsMetadataAndDeclarations) {
  const PluginRegistry r = fixtures();
  const auto* rec = r.find("slip", "fixture_linear");
  ASSERT_NE(rec, nullptr);
  EXPECT_EQ(rec->version, "2.1.0");
  EXPECT_EQ(rec->description, "Test fixture: Qbar = f (1 + scale Kn^order).");
  EXPECT_EQ(rec->compiler, HDISIM_COMPILER_ID);
  EXPECT_EQ(rec->library, fs::canonical(kGood / "libfixture_slip.so"));
  ASSERT_EQ(rec->params.specs().size(), 4u);
  EXPECT_EQ(rec->params.specs()[1].name, "order");
  EXPECT_EQ(rec->params.specs()[1].range_text(), "in [1, 3]");
  EXPECT_EQ(r.find("slip", "fixture_penalty"), nullptr);  // wrong kind
  EXPECT_EQ(r.names("contact"), std::vector<std::string>{"fixture_penalty"});
  ASSERT_EQ(r.all().size(), 2u);
  EXPECT_EQ(r.all()[0].kind, "contact");  // sorted by (kind, name)
  EXPECT_EQ(r.search_path(), std::vector<fs::path>{kGood});
}

TEST(PluginRegistry, FillsDefaultsAndPassesGivenParameters) {
  const PluginRegistry r = fixtures();
  const double kn = 0.5 * std::sqrt(M_PI);
  EXPECT_NEAR(qbar(*r.create<SlipModel>("slip", "fixture_linear", {}), 1.0), 1 + 6 * kn, 1e-14);
  Params p;
  p.set("scale", 2.0);
  p.set("order", std::int64_t{2});
  p.set("mode", std::string("doubled"));
  EXPECT_NEAR(qbar(*r.create<SlipModel>("slip", "fixture_linear", p), 1.0), 2 * (1 + 2 * kn * kn), 1e-14);
}

TEST(PluginRegistry, UnknownNameListsValidNamesWithSuggestion) {
  const PluginRegistry r = fixtures();
  EXPECT_EQ(error_of([&] { r.create<SlipModel>("slip", "fixture_linaer", {}); }),
            "unknown slip model 'fixture_linaer'; did you mean 'fixture_linear'? valid slip models: "
            "fixture_linear (plugin folders searched: " + kGood.string() + ")");
  EXPECT_EQ(error_of([&] { r.create<hdisim::SuspensionModel>("suspension", "linear", {}); }),
            "unknown suspension model 'linear'; valid suspension models: (none) (plugin folders searched: " +
                kGood.string() + ")");
  EXPECT_EQ(error_of([&] { r.create<SlipModel>("slpi", "x", {}); }),
            "unknown plugin kind 'slpi'; did you mean 'slip'? known kinds: adhesion, contact, disk_profile, "
            "friction, slip, suspension");
}

TEST(PluginRegistry, RequestedInterfaceMustMatchTheKind) {
  const PluginRegistry r = fixtures();
  EXPECT_EQ(error_of([&] { r.create<hdisim::ContactModel>("slip", "fixture_linear", {}); }),
            "a slip model is a hdisim::SlipModel, it cannot be created as another interface");
  EXPECT_NE(r.create<hdisim::ContactModel>("contact", "fixture_penalty", [] {
              Params p;
              p.set("stiffness_Pa_m", 1e12);
              return p;
            }()),
            nullptr);
}

TEST(PluginRegistry, ChecksParametersAgainstTheDeclaration) {
  const PluginRegistry r = fixtures();
  Params bad;
  bad.set("scale", -1.0);
  EXPECT_EQ(error_of([&] { r.create<SlipModel>("slip", "fixture_linear", bad); }),
            "slip plugin 'fixture_linear': parameter 'scale': expected a value >= 0, got -1");
  Params typo;
  typo.set("scael", 1.0);
  EXPECT_EQ(error_of([&] { r.create<SlipModel>("slip", "fixture_linear", typo); }),
            "slip plugin 'fixture_linear': unknown parameter 'scael'; did you mean 'scale'? valid parameters: "
            "scale, order, mode, report_spacing");
  EXPECT_EQ(error_of([&] { r.create<hdisim::ContactModel>("contact", "fixture_penalty", {}); }),
            "contact plugin 'fixture_penalty': missing required parameter 'stiffness_Pa_m'");
}

TEST(PluginRegistry, FactoryErrorsNameThePlugin) {
  const PluginRegistry r = fixtures();
  Params p;
  p.set("mode", std::string("doubled"));
  p.set("order", std::int64_t{3});
  EXPECT_EQ(error_of([&] { r.create<SlipModel>("slip", "fixture_linear", p); }),
            "slip plugin 'fixture_linear' (" + fs::canonical(kGood / "libfixture_slip.so").string() +
                ") refused its parameters: mode \"doubled\" needs order <= 2");
}

TEST(PluginRegistry, MovedRegistryKeepsItsPlugins) {
  PluginRegistry a = fixtures();
  PluginRegistry b = std::move(a);
  EXPECT_NE(b.find("slip", "fixture_linear"), nullptr);
  EXPECT_NEAR(qbar(*b.create<SlipModel>("slip", "fixture_linear", {}), 1e6), 1.0, 1e-5);
}

TEST(PluginRegistry, BuiltinDirIsNextToTheExecutable) {
  // Test executables live in build/bin like hdisim, so they see the same folder.
  EXPECT_EQ(hdisim::builtin_plugin_dir(), fs::path(HDISIM_PLUGIN_DIR).lexically_normal());
}

TEST(PluginRegistry, WithDefaultsScansBuiltinsAndTheEnvironmentPath) {
  ::setenv("HDISIM_PLUGIN_PATH", (":" + kGood.string() + ":").c_str(), 1);
  const PluginRegistry r = PluginRegistry::with_defaults();
  EXPECT_NE(r.find("slip", "fixture_linear"), nullptr);
  EXPECT_NE(r.find("suspension", "linear"), nullptr) << "built-in plugins/suspension/linear";
  ASSERT_GE(r.search_path().size(), 2u);
  EXPECT_EQ(r.search_path().front(), hdisim::builtin_plugin_dir());
  EXPECT_EQ(r.search_path().back(), kGood);

  ::setenv("HDISIM_PLUGIN_PATH", "/no/such/folder", 1);
  EXPECT_EQ(error_of([] { PluginRegistry::with_defaults(); }),
            "plugin folder '/no/such/folder' from $HDISIM_PLUGIN_PATH does not exist");
  ::unsetenv("HDISIM_PLUGIN_PATH");
}
