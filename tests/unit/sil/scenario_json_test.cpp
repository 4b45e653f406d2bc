#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "physics/toml_reader.hpp"
#include "physics/scenario.hpp"
#include "physics/scenario_json.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>

// divepilot-sim --check --json's text (physics/scenario_json.hpp): it parses as JSON, holds the
// values the loader resolved (read back bit for bit), and is the same text for the same scenario.

using namespace divepilot::sil;
using namespace divepilot::sil::test;

namespace {

// A strict little JSON reader for the test: objects keep their key order; a number keeps its text.
struct Json {
  enum class Kind { null, boolean, number, string, array, object } kind = Kind::null;
  bool b = false;
  std::string text;  // string value, or a number's digits as printed
  std::vector<Json> items;
  std::vector<std::pair<std::string, Json>> members;

  [[nodiscard]] const Json& operator[](const std::string& key) const {
    for (const auto& [k, v] : members) {
      if (k == key) return v;
    }
    FAIL(("no key " + key).c_str());
    return *this;
  }
  [[nodiscard]] const Json& operator[](std::size_t i) const { return items.at(i); }
  [[nodiscard]] double num() const {
    CHECK(kind == Kind::number);
    return std::strtod(text.c_str(), nullptr);
  }
  [[nodiscard]] bool is_null() const { return kind == Kind::null; }
};

class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}

  Json document() {
    Json v = value();
    ws();
    if (i_ != s_.size()) fail("text after the value");
    return v;
  }

 private:
  [[noreturn]] void fail(const char* what) const {
    throw ConfigError("JSON: " + std::string(what) + " at offset " + std::to_string(i_));
  }
  void ws() {
    while (i_ < s_.size() && std::strchr(" \t\r\n", s_[i_]) != nullptr) ++i_;
  }
  bool eat(char c) {
    ws();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!eat(c)) fail("unexpected character");
  }
  bool word(const char* w) {
    const std::size_t n = std::strlen(w);
    if (s_.compare(i_, n, w) != 0) return false;
    i_ += n;
    return true;
  }
  std::string string() {
    expect('"');
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      char c = s_[i_++];
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c == '\\') {
        if (i_ >= s_.size()) fail("unterminated escape");
        const char e = s_[i_++];
        if (e == 'u') {
          if (i_ + 4 > s_.size()) fail("short \\u escape");
          c = static_cast<char>(std::strtol(s_.substr(i_, 4).c_str(), nullptr, 16));
          i_ += 4;
        } else {
          const char* from = "\"\\/bfnrt";
          const char* to = "\"\\/\b\f\n\r\t";
          const char* p = std::strchr(from, e);
          if (p == nullptr) fail("bad escape");
          c = to[p - from];
        }
      }
      out += c;
    }
    expect('"');
    return out;
  }
  Json value() {
    ws();
    Json v;
    if (i_ >= s_.size()) fail("end of text");
    const char c = s_[i_];
    if (c == '{') {
      v.kind = Json::Kind::object;
      ++i_;
      if (!eat('}')) {
        do {
          ws();
          std::string k = string();
          expect(':');
          v.members.emplace_back(std::move(k), value());
        } while (eat(','));
        expect('}');
      }
    } else if (c == '[') {
      v.kind = Json::Kind::array;
      ++i_;
      if (!eat(']')) {
        do v.items.push_back(value());
        while (eat(','));
        expect(']');
      }
    } else if (c == '"') {
      v.kind = Json::Kind::string;
      v.text = string();
    } else if (word("true") || word("false")) {
      v.kind = Json::Kind::boolean;
      v.b = s_[i_ - 1] == 'e' && s_[i_ - 2] == 'u';
    } else if (word("null")) {
      v.kind = Json::Kind::null;
    } else {
      // RFC 8259 number: -? (0 | [1-9][0-9]*) (. [0-9]+)? ([eE] [+-]? [0-9]+)?
      const std::size_t start = i_;
      auto digits = [&] {
        const std::size_t d = i_;
        while (i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9') ++i_;
        if (i_ == d) fail("digit expected");
      };
      if (s_[i_] == '-') ++i_;
      if (i_ < s_.size() && s_[i_] == '0') {
        ++i_;
      } else {
        digits();
      }
      if (i_ < s_.size() && s_[i_] == '.') ++i_, digits();
      if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
        ++i_;
        if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
        digits();
      }
      v.kind = Json::Kind::number;
      v.text = s_.substr(start, i_ - start);
    }
    return v;
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

Json parse(const std::string& text) { return Parser(text).document(); }

std::string json_of(const std::string& rel) { return scenario_json(load_scenario(sil_path(rel))); }

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_GROUP(ScenarioJson){};

TEST(ScenarioJson, AKnownScenarioGivesItsValues) {
  const std::string text = json_of("scenarios/cristi1990-dive-100ft.toml");
  const Json j = parse(text);
  CHECK(j.kind == Json::Kind::object);
  const char* order[] = {"file", "bases", "scenario", "autopilot", "vehicle", "actuators", "initial",
                         "environment", "sensors", "mission", "faults", "expect"};
  LONGS_EQUAL(12, j.members.size());
  for (std::size_t i = 0; i < 12; ++i) STRCMP_EQUAL(order[i], j.members[i].first.c_str());
  STRCMP_EQUAL(sil_path("scenarios/cristi1990-dive-100ft.toml").c_str(), j["file"].text.c_str());
  LONGS_EQUAL(0, j["bases"].items.size());
  STRCMP_EQUAL("cristi1990-dive-100ft", j["scenario"]["name"].text.c_str());
  STRCMP_EQUAL("300", j["scenario"]["duration_s"].text.c_str());
  STRCMP_EQUAL("50", j["scenario"]["control_rate_hz"].text.c_str());
  STRCMP_EQUAL("4", j["scenario"]["substeps"].text.c_str());
  STRCMP_EQUAL("1990", j["scenario"]["seed"].text.c_str());
  const std::string config = std::filesystem::path(sil_path("scenarios/cristi1990-fig3.autopilot.toml")).lexically_normal().string();
  STRCMP_EQUAL(config.c_str(), j["autopilot"]["config"].text.c_str());
  CHECK(j["autopilot"]["law"].is_null());
  const Json& nominal = j["vehicle"]["nominal"];
  STRCMP_EQUAL("linear", nominal["kind"].text.c_str());
  CHECK(nominal["file"].text.find("vehicles/cristi1990-nominal-linear.toml") != std::string::npos);
  DOUBLES_EQUAL(6.0 * 0.3048, nominal["linear"]["speed_m_s"].num(), 1e-12);  // Cristi1990's U0 = 6 ft/s
  LONGS_EQUAL(4, nominal["linear"]["A"].items.size());
  // limit_rad = 22.92 deg as written to 17 digits, printed so it reads back to the same double.
  CHECK(same_bits(22.92 * std::numbers::pi / 180.0, j["actuators"]["stern_plane"]["limit_rad"].num()));
  STRCMP_EQUAL("0", j["actuators"]["stern_plane"]["time_constant_s"].text.c_str());
  STRCMP_EQUAL("0", j["initial"]["z_m"].text.c_str());
  STRCMP_EQUAL("50", j["sensors"]["depth"]["rate_hz"].text.c_str());
  STRCMP_EQUAL("1025", j["sensors"]["depth"]["water_density_kg_m3"].text.c_str());
  STRCMP_EQUAL("none", j["environment"]["waves"]["model"].text.c_str());
  LONGS_EQUAL(0, j["environment"]["seabed"]["points"].items.size());
  LONGS_EQUAL(1, j["mission"].items.size());
  STRCMP_EQUAL("30.48", j["mission"][0]["depth_m"].text.c_str());
  CHECK(j["mission"][0]["speed_m_s"].is_null());
  CHECK(j["mission"][0]["mode"].is_null());
  LONGS_EQUAL(0, j["faults"].items.size());
  CHECK(j["expect"]["present"].kind == Json::Kind::boolean && !j["expect"]["present"].b);
  CHECK(j["expect"]["mode"].is_null());
}

TEST(ScenarioJson, FaultsAndExpectAsResolved) {
  const Json j = parse(json_of("scenarios/faults/depth-bad-crc.toml"));
  LONGS_EQUAL(1, j["faults"].items.size());
  const Json& f = j["faults"][0];
  STRCMP_EQUAL("bad_crc", f["kind"].text.c_str());
  STRCMP_EQUAL("pressure", f["node"].text.c_str());
  CHECK(f["channel"].is_null());
  STRCMP_EQUAL("90", f["start_s"].text.c_str());
  STRCMP_EQUAL("110", f["end_s"].text.c_str());  // start_s + duration_s
  STRCMP_EQUAL("1", f["fraction"].text.c_str());  // the default
  const Json& e = j["expect"];
  CHECK(e["present"].b);
  LONGS_EQUAL(1, e["faults"].items.size());
  STRCMP_EQUAL("depth_stale", e["faults"][0].text.c_str());
  STRCMP_EQUAL("ABORT", e["mode"].text.c_str());
  CHECK(e["degraded"].kind == Json::Kind::boolean && !e["degraded"].b);
  CHECK(e["no_faults"].is_null());
  STRCMP_EQUAL("15", e["detect_within_cycles"].text.c_str());
  STRCMP_EQUAL("89", e["max_depth_margin_m"].text.c_str());
  CHECK(e["min_altitude_m"].is_null());
  // A fault without duration_s lasts to the end: end_s = inf, which JSON writes null.
  const Json d = parse(json_of("scenarios/faults/depth-dropout.toml"));
  CHECK(d["faults"][0]["end_s"].is_null());
  STRCMP_EQUAL("sensor_dropout", d["faults"][0]["kind"].text.c_str());
  // An id_range is expanded to every identifier.
  const Json flood = parse(json_of("scenarios/faults/frame-flood.toml"));
  LONGS_EQUAL(0x6FF - 0x400 + 1, flood["faults"][0]["ids"].items.size());
  STRCMP_EQUAL("1024", flood["faults"][0]["ids"][0].text.c_str());
}

// Random draws (a 30 % perturbation of every coefficient, derived seeds) are where a printed
// number that does not read back exactly would show: every one is compared bit for bit.
TEST(ScenarioJson, EveryNumberReadsBackBitForBit) {
  const Scenario s = load_scenario(sil_path("scenarios/waves-remus100.toml"));
  const Json j = parse(scenario_json(s));
  const Json& truth = j["vehicle"]["truth"]["remus100"];
  LONGS_EQUAL(29, truth.members.size());
  const double* coeffs[] = {&s.vehicle.remus100.Xudot, &s.vehicle.remus100.Zww, &s.vehicle.remus100.Muuds,
                            &s.vehicle.remus100.Muq};
  const char* names[] = {"Xudot", "Zww", "Muuds", "Muq"};
  for (int i = 0; i < 4; ++i) CHECK_TEXT(same_bits(*coeffs[i], truth[names[i]].num()), names[i]);
  CHECK(!same_bits(s.vehicle.remus100.Zww, s.nominal_vehicle.remus100.Zww));  // it was perturbed
  CHECK(same_bits(s.nominal_vehicle.remus100.Zww, j["vehicle"]["nominal"]["remus100"]["Zww"].num()));
  CHECK(same_bits(s.initial_state[0], j["initial"]["u_m_s"].num()));
  CHECK(same_bits(s.waves.encounter_angle_rad, j["environment"]["waves"]["encounter_angle_rad"].num()));
  // 64-bit seeds: exact integers (beyond a double's 53 bits).
  STRCMP_EQUAL(std::to_string(s.waves.seed).c_str(), j["environment"]["waves"]["seed"].text.c_str());
  STRCMP_EQUAL(std::to_string(s.sensors.depth.channel.seed).c_str(), j["sensors"]["depth"]["seed"].text.c_str());
  STRCMP_EQUAL(std::to_string(s.perturbation.seed).c_str(), j["vehicle"]["perturbation"]["seed"].text.c_str());
  for (const auto& [k, v] : j["sensors"].members) {
    for (const auto& [field, x] : v.members) {
      if (x.kind == Json::Kind::number) CHECK_TEXT(std::isfinite(x.num()), (k + "." + field).c_str());
    }
  }
}

TEST(ScenarioJson, SameScenarioSameText) {
  const std::string a = json_of("scenarios/faults/servo-slow.toml");
  CHECK(a == json_of("scenarios/faults/servo-slow.toml"));
  CHECK(a.rfind("{\n  \"file\": ", 0) == 0);
  CHECK(a.find("\n  \"bases\": [") != std::string::npos);
  CHECK(a.back() == '\n');
  (void)parse(a);
}

TEST(ScenarioJson, StringsAreEscaped) {
  const auto dir = scratch_dir("divepilot_sil_json_test");
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(sil_path("vehicles/remus100.toml"), dir / "remus100.toml",
                             std::filesystem::copy_options::overwrite_existing);
  const auto path = dir / "q.toml";
  std::ofstream(path) << "[scenario]\nname = \"a \\\"quoted\\\" \\\\ name\\twith a tab\"\nduration_s = 1.5\nseed = 3\n"
                         "[vehicle]\nfile = \"remus100.toml\"\n[initial]\nz_m = 0.1\n";
  const Json j = parse(scenario_json(load_scenario(path.string())));
  STRCMP_EQUAL("a \"quoted\" \\ name\twith a tab", j["scenario"]["name"].text.c_str());
  STRCMP_EQUAL("1.5", j["scenario"]["duration_s"].text.c_str());
  STRCMP_EQUAL("0.1", j["initial"]["z_m"].text.c_str());
  STRCMP_EQUAL("remus100", j["vehicle"]["truth"]["kind"].text.c_str());
  CHECK(j["autopilot"]["config"].is_null());
}
