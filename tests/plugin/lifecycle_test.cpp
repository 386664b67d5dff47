// The system shall keep a plugin library loaded as long as any object it created
// is alive, load a library only once however often it is named, and refuse, before
// running any of its code but the metadata, a library that is not a plugin or was
// built for another SDK ABI.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "hdisim/plugin/registry.hpp"
#include "plugin_test_support.hpp"
#include "hdisim/slip_model.hpp"

namespace fs = std::filesystem;
using hdisim::PluginError;
using hdisim::PluginRegistry;

namespace {

const fs::path kFixtures = HDISIM_TEST_PLUGIN_DIR;
const fs::path kGoodSlip = kFixtures / "good" / "libfixture_slip.so";

bool is_loaded(const fs::path& lib) {
  // RTLD_NOLOAD finds an already loaded library without loading it.
  void* h = ::dlopen(lib.c_str(), RTLD_LAZY | RTLD_NOLOAD);
  if (h) ::dlclose(h);
  return h != nullptr;
}

using plugin_test::error_of;

double qbar_at(const hdisim::SlipModel& m, double d) {
  double q = 0;
  m.flow_factor(std::span(&d, 1), std::span(&d, 1), std::span(&q, 1), {});
  return q;
}

}  // namespace

TEST(PluginLifecycle, ObjectStaysValidAfterRegistryIsDropped) {
  std::shared_ptr<hdisim::SlipModel> slip;
  {
    PluginRegistry registry;
    registry.add_library(kGoodSlip);
    slip = registry.create<hdisim::SlipModel>("slip", "fixture_linear", {});
  }
  ASSERT_TRUE(is_loaded(kGoodSlip)) << "the object's library was unloaded with the registry";
  // Qbar(1) = 1 + 6 Kn, Kn = sqrt(pi)/2: runs the plugin's code through its vtable.
  EXPECT_NEAR(qbar_at(*slip, 1.0), 1.0 + 6.0 * 0.5 * std::sqrt(M_PI), 1e-14);
  slip.reset();
  EXPECT_FALSE(is_loaded(kGoodSlip)) << "the last object released its library, which should unload";
}

TEST(PluginLifecycle, LoadingTheSameLibraryTwiceIsANoOp) {
  PluginRegistry registry;
  const auto& first = registry.add_library(kGoodSlip);
  EXPECT_EQ(first.name, "fixture_linear");
  const auto& again = registry.add_library(kFixtures / "good" / "." / "libfixture_slip.so");
  EXPECT_EQ(&first, &again);
  registry.scan(kFixtures / "good");
  registry.scan(kFixtures / "good");
  ASSERT_EQ(registry.all().size(), 2u);  // fixture_slip and fixture_contact, once each
  EXPECT_EQ(registry.names("slip"), std::vector<std::string>{"fixture_linear"});
}

TEST(PluginLifecycle, TwoRegistriesShareOneLoadedLibrary) {
  PluginRegistry a, b;
  a.add_library(kGoodSlip);
  b.add_library(kGoodSlip);
  auto from_a = a.create<hdisim::SlipModel>("slip", "fixture_linear", {});
  a = PluginRegistry();
  EXPECT_TRUE(is_loaded(kGoodSlip));
  EXPECT_NEAR(qbar_at(*b.create<hdisim::SlipModel>("slip", "fixture_linear", {}), 2.0), qbar_at(*from_a, 2.0),
              0.0);
}

TEST(PluginLifecycle, LibraryWithoutTheAliasIsRefused) {
  const fs::path lib = kFixtures / "no_alias" / "libfixture_no_alias.so";
  PluginRegistry registry;
  EXPECT_EQ(error_of([&] { registry.add_library(lib); }),
            "library " + lib.string() +
                " is not an hdisim plugin: it exports no 'hdisim_plugin_info' alias (build it with "
                "HDISIM_PLUGIN(...) from hdisim/plugin.hpp)");
  // A plugin folder holds plugins only, so scanning one with a stray library fails too.
  EXPECT_EQ(error_of([&] { registry.scan(lib.parent_path()); }).find("library " + lib.string() + " is not"), 0u);
  EXPECT_TRUE(registry.all().empty());
}

TEST(PluginLifecycle, AbiMismatchIsRefusedNamingBothVersions) {
  const fs::path lib = kFixtures / "abi" / "libfixture_abi.so";
  PluginRegistry registry;
  // The fixture's params and factory abort, so reaching this assertion also proves
  // the loader refused it from the metadata alone.
  EXPECT_EQ(error_of([&] { registry.add_library(lib); }),
            "plugin " + lib.string() + " was built for hdisim SDK ABI " + std::to_string(hdisim::kSdkAbiVersion + 1) +
                ", this hdisim has ABI " + std::to_string(hdisim::kSdkAbiVersion) + "; rebuild it against this SDK");
  EXPECT_TRUE(registry.all().empty());
}

TEST(PluginLifecycle, CompilerMismatchIsRefusedNamingBothCompilers) {
  const fs::path lib = kFixtures / "compiler" / "libfixture_compiler.so";
  PluginRegistry registry;
  EXPECT_EQ(error_of([&] { registry.add_library(lib); }),
            "plugin " + lib.string() + " was built with compiler fictional-99, this hdisim with " +
                HDISIM_COMPILER_ID + "; rebuild it with the same compiler");
}

TEST(PluginLifecycle, UnknownKindIsRefused) {
  const fs::path lib = kFixtures / "kind" / "libfixture_kind.so";
  PluginRegistry registry;
  EXPECT_EQ(error_of([&] { registry.add_library(lib); }),
            "plugin " + lib.string() +
                " declares unknown kind 'warp_drive'; known kinds: adhesion, contact, disk_profile, friction, "
                "slip, suspension");
}

TEST(PluginLifecycle, SameNameFromTwoFilesIsAnErrorNamingBoth) {
  const fs::path copy = kFixtures / "copy" / "libfixture_slip_copy.so";
  PluginRegistry registry;
  registry.add_library(kGoodSlip);
  EXPECT_EQ(error_of([&] { registry.add_library(copy); }),
            "slip plugin 'fixture_linear' is defined twice: in " + kGoodSlip.string() + " and in " + copy.string());
  EXPECT_EQ(registry.all().size(), 1u);
}

TEST(PluginLifecycle, MissingFileAndNonLibraryAreRefused) {
  PluginRegistry registry;
  const fs::path missing = kFixtures / "good" / "libnothing.so";
  EXPECT_EQ(error_of([&] { registry.add_library(missing); }),
            "plugin library " + missing.string() + " does not exist");
  const fs::path dir = fs::temp_directory_path() / "hdisim_lifecycle_test";
  fs::create_directories(dir);
  const fs::path text = dir / "libtext.so";
  std::ofstream(text) << "not an ELF file\n";
  const std::string msg = error_of([&] { registry.add_library(text); });
  EXPECT_EQ(msg.rfind("cannot load plugin library " + fs::canonical(text).string() + ": ", 0), 0u) << msg;
  EXPECT_EQ(error_of([&] { registry.scan(dir / "absent"); }),
            "plugin folder '" + (dir / "absent").string() + "' does not exist");
  fs::remove_all(dir);
}
