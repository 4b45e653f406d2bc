// A law's view of the configuration file (app/config/law_section_reader.hpp): keys below the law's
// table, the shared reader's checks and message format, the first failure kept and thrown once
// the law's (non-throwing) reader has returned.
#include <complex>
#include <string>

#include "app/config/law_section_reader.hpp"

#include <CppUTest/TestHarness.h>

using divepilot::app::config::ConfigError;
using divepilot::app::config::LawSectionReader;
using divepilot::app::config::TomlReader;

namespace {

// What rethrow() throws ("" if nothing).
std::string thrown(const LawSectionReader& s) {
  try {
    s.rethrow();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST_GROUP(LawSectionReader){};

TEST(LawSectionReader, ReadsKeysBelowTheLawsTableAndKeepsDefaultsOfAbsentOnes) {
  const toml::table root = TomlReader::parse_text("[law_x]\ngain = 2.5\nsteps = 7\nk = [1, 2, 3]\n"
                                                  "poles_per_s = [-1.0, [-2.0, 0.5], [-2.0, -0.5]]\n",
                                                  "inline");
  TomlReader top(root, "inline");
  LawSectionReader s(top, "law_x");
  double gain = 0.0, absent = 4.0;
  int steps = 0;
  double k[3]{};
  std::complex<double> p[3]{};
  s.number("gain", gain, 0.0, 10.0, "0 .. 10");
  s.number("absent", absent, 0.0, 10.0, "0 .. 10");
  s.integer("steps", steps, 1, 100, "1 .. 100");
  s.numbers("k", k, 3, -10.0, 10.0, "3 numbers");
  s.poles("poles_per_s", p, 3);
  STRCMP_EQUAL("", thrown(s).c_str());
  top.finish();  // every key of [law_x] was read
  DOUBLES_EQUAL(2.5, gain, 0.0);
  DOUBLES_EQUAL(4.0, absent, 0.0);
  LONGS_EQUAL(7, steps);
  DOUBLES_EQUAL(3.0, k[2], 0.0);
  DOUBLES_EQUAL(0.5, p[1].imag(), 0.0);
  DOUBLES_EQUAL(-0.5, p[2].imag(), 0.0);
}

// The first bad value is the one reported, in the one format with the table's key; the reads after
// it change nothing (the law carries on without knowing, as flight code cannot throw).
TEST(LawSectionReader, TheFirstFailureIsThrownAfterTheLawReturnsAndLaterReadsChangeNothing) {
  const toml::table root = TomlReader::parse_text("[law_x]\ngain = 12.0\nother = 1.0\n", "inline");
  TomlReader top(root, "inline");
  LawSectionReader s(top, "law_x");
  double gain = 1.0, other = 5.0;
  s.number("gain", gain, 0.0, 10.0, "0 .. 10 rad");
  s.number("other", other, 0.0, 10.0, "0 .. 10");
  s.fail("other", "a second reason", "never shown");
  DOUBLES_EQUAL(1.0, gain, 0.0);
  DOUBLES_EQUAL(5.0, other, 0.0);
  STRCMP_EQUAL("inline:2: key 'law_x.gain' = 12: out of range; accepted 0 .. 10 rad", thrown(s).c_str());
}

TEST(LawSectionReader, ACrossCheckFailureNamesTheKey) {
  const toml::table root = TomlReader::parse_text("[law_x]\nlo = 3\n", "inline");
  TomlReader top(root, "inline");
  LawSectionReader s(top, "law_x");
  double lo = 0.0;
  s.number("lo", lo, 0.0, 10.0, "0 .. 10");
  s.fail("lo", "above hi", "<= law_x.hi");
  STRCMP_EQUAL("inline:2: key 'law_x.lo' = 3: above hi; accepted <= law_x.hi", thrown(s).c_str());
}

TEST(LawSectionReader, BadPolesAreOneMessage) {
  const toml::table root = TomlReader::parse_text("[law_x]\npoles_per_s = [-1.0, \"x\", -2.0]\n", "inline");
  TomlReader top(root, "inline");
  LawSectionReader s(top, "law_x");
  std::complex<double> p[3]{{-1.0, 0.0}, {-1.0, 0.0}, {-1.0, 0.0}};
  s.poles("poles_per_s", p, 3);
  const std::string e = thrown(s);
  STRCMP_CONTAINS("key 'law_x.poles_per_s'", e.c_str());
  STRCMP_CONTAINS("element 1 is neither a number nor [re, im]", e.c_str());
  DOUBLES_EQUAL(-1.0, p[1].real(), 0.0);  // unchanged
}
