// tools/bootstrap: its package list covers every dependency the build looks up, and after the
// test command has run it, nothing on the list is missing.
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "run_command.hpp"

#include <CppUTest/TestHarness.h>

using divepilot::test::run_command;

namespace {

const std::string kSource = DIVEPILOT_SOURCE_DIR;

std::set<std::string> lines_of(const std::string& text) {
  std::set<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) out.insert(line);
  }
  return out;
}

}  // namespace

TEST_GROUP(Bootstrap){};

TEST(Bootstrap, ListsEveryPackageNamedByTheDependencyLookup) {
  // cmake/Dependencies.cmake names the Debian package of each find_package in a comment.
  std::ifstream deps(kSource + "/cmake/Dependencies.cmake");
  std::stringstream text;
  text << deps.rdbuf();
  const std::string s = text.str();
  const std::regex package_comment(R"(find_package\([^)]*\)\s*#\s*([a-z0-9.+-]+-dev))");
  const auto listed = lines_of(run_command(kSource + "/tools/bootstrap --list").out);
  int named = 0;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), package_comment); it != std::sregex_iterator(); ++it) {
    const std::string pkg = (*it)[1];
    CHECK_TEXT(listed.count(pkg) == 1, ("not in tools/bootstrap --list: " + pkg).c_str());
    ++named;
  }
  CHECK_TEXT(named >= 4, "expected Eigen, CppUTest, toml++ and CLI11 in cmake/Dependencies.cmake");
}

TEST(Bootstrap, CrossListAddsTheArm64TargetLibraries) {
  const auto host = lines_of(run_command(kSource + "/tools/bootstrap --list").out);
  const auto cross = lines_of(run_command(kSource + "/tools/bootstrap --cross --list").out);
  CHECK(cross.size() > host.size());
  for (const auto& p : host) CHECK_TEXT(cross.count(p) == 1, p.c_str());
  CHECK(cross.count("libcpputest-dev:arm64") == 1);
  CHECK(cross.count("qemu-user") == 1);
}

TEST(Bootstrap, EveryListedPackageIsInstalledAndCheckAgrees) {
  const auto listed = lines_of(run_command(kSource + "/tools/bootstrap --list").out);
  for (const auto& p : listed) {
    const auto r = run_command("dpkg-query -W -f='${db:Status-Abbrev}' " + divepilot::test::shell_quote(p));
    CHECK_TEXT(r.out.rfind("ii", 0) == 0, ("not installed: " + p).c_str());
  }
  const auto check = run_command(kSource + "/tools/bootstrap --check");
  CHECK_EQUAL_TEXT(0, check.exit_status, check.out.c_str());
  CHECK(check.out.find("all ") != std::string::npos);
}

TEST(Bootstrap, UnknownOptionExitsTwo) {
  const auto r = run_command(kSource + "/tools/bootstrap --frobnicate");
  CHECK_EQUAL(2, r.exit_status);
  CHECK(r.err.find("unknown option '--frobnicate'") != std::string::npos);
}
