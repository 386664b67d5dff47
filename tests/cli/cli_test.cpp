// The system shall offer subcommands with --help each, report unknown commands and
// options on stderr with a non-zero exit, print its version, and exit 0 on success,
// 1 on a user error and 2 on a usage error.
#include <gtest/gtest.h>

#include "cli_test_support.hpp"
#include "hdisim/cli/command.hpp"
#include "hdisim/plugin.hpp"

using cli_test::run;

TEST(Cli, VersionNamesTheSdkAbi) {
  const auto r = run({"--version"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, std::string("hdisim ") + HDISIM_VERSION + " (plugin SDK ABI 4, " + HDISIM_COMPILER_ID + ")\n");
}

TEST(Cli, OverviewListsEveryCommandOfTheTable) {
  const auto r = run({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("usage: hdisim COMMAND [options]\n", 0), 0u);
  for (const auto& c : hdisim::cli::commands()) {
    const auto spec = c.spec();
    EXPECT_NE(r.out.find("  " + spec.name + " "), std::string::npos) << spec.name;
    EXPECT_NE(r.out.find(spec.summary), std::string::npos) << spec.name;
  }
  const auto bare = run({});
  EXPECT_EQ(bare.exit_code, 2);
  EXPECT_EQ(bare.out, "");
  EXPECT_EQ(bare.err, r.out);
}

TEST(Cli, EveryCommandHasHelp) {
  for (const auto& c : hdisim::cli::commands()) {
    const auto spec = c.spec();
    const auto r = run({spec.name, "--help"});
    EXPECT_EQ(r.exit_code, 0) << spec.name;
    EXPECT_EQ(r.out, hdisim::cli::help_text(spec)) << spec.name;
    EXPECT_EQ(r.out.rfind("usage: hdisim " + spec.name, 0), 0u) << r.out;
    EXPECT_NE(r.out.find("  -h, --help"), std::string::npos) << spec.name;
    EXPECT_EQ(run({spec.name, "-h"}).out, r.out);
  }
}

TEST(Cli, UnknownCommandIsAUsageError) {
  std::string names;
  for (const auto& c : hdisim::cli::commands()) names += (names.empty() ? "" : ", ") + c.spec().name;
  const auto r = run({"chek", "x.toml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "hdisim: unknown command 'chek'; did you mean 'check'? commands: " + names +
                       "\n(see `hdisim --help`)\n");
  EXPECT_EQ(run({"--frobnicate"}).err,
            "hdisim: unknown option '--frobnicate'; commands: " + names + "\n(see `hdisim --help`)\n");
}

TEST(Cli, UnknownOptionAndMissingArgumentsAreUsageErrors) {
  auto r = run({"check", "x.toml", "--sett", "a.b=1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "hdisim check: unknown option '--sett'; did you mean '--set'? valid options: --set, --output, "
            "--plugin-path, --help\n(see `hdisim check --help`)\n");
  r = run({"check"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "hdisim check: missing CONFIG\n(see `hdisim check --help`)\n");
  r = run({"check", "a.toml", "b.toml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "hdisim check: unexpected argument 'b.toml'\n(see `hdisim check --help`)\n");
  r = run({"check", "a.toml", "--set"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "hdisim check: option '--set' needs a value SECTION.KEY=VALUE\n(see `hdisim check --help`)\n");
  r = run({"check", "a.toml", "-o", "x", "--output=y"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "hdisim check: option '--output' given twice\n(see `hdisim check --help`)\n");
  r = run({"docs", "conifg"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "hdisim docs: unknown topic 'conifg'; did you mean 'config'? topics: config\n"
                   "(see `hdisim docs --help`)\n");
}
