// The system shall let a researcher swap any law of the shipped config for any other
// built-in one with a single `--set KIND.model=NAME`: every plugin `hdisim plugins`
// lists (and "none" for the physics that may be off) is one override away from
// configs/femto_mtp.toml, and the config's tables of the unused models are all valid.
#include <gtest/gtest.h>
#include "../support/release_only.hpp"

#include <map>
#include <set>
#include <sstream>

#include "cli_test_support.hpp"
#include "hdisim/config/schema.hpp"

namespace {

using cli_test::run;

// kind -> names, from the listing's header lines "KIND NAME VERSION".
std::map<std::string, std::set<std::string>> listed_plugins() {
  const auto r = run({"plugins"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::map<std::string, std::set<std::string>> out;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == ' ') continue;
    std::istringstream words(line);
    std::string kind, name, version;
    words >> kind >> name >> version;
    out[kind].insert(name);
  }
  return out;
}

TEST(ModelSwap, EveryBuiltInModelIsOneSetAwayFromTheShippedConfig) {
  HDISIM_RELEASE_ONLY();
  const auto plugins = listed_plugins();
  std::size_t checked = 0;
  for (const auto& section : hdisim::plugin_sections()) {
    ASSERT_TRUE(plugins.count(section.kind)) << "no built-in " << section.kind << " plugin listed";
    std::set<std::string> names = plugins.at(section.kind);
    if (!section.default_model) names.insert("none");
    for (const auto& name : names) {
      const std::string set = section.kind + ".model=" + name;
      const auto r = run({"check", cli_test::kFemtoConfig, "--set", set});
      EXPECT_EQ(r.exit_code, 0) << "--set " << set << ":\n" << r.err;
      EXPECT_EQ(r.err, "") << "--set " << set;  // no warning about any model's table
      const std::string chosen = " " + section.kind + "=" + (name == "none" ? "off" : name);
      EXPECT_NE((" " + r.out).find(chosen), std::string::npos) << "--set " << set << ":\n" << r.out;
      ++checked;
    }
  }
  // 7 slip laws, 1 suspension, 3 contact models, 2 adhesion laws, 1 friction law,
  // 3 disk profiles, and "none" for the four kinds that may be off.
  EXPECT_EQ(checked, 21u);
}

}  // namespace
