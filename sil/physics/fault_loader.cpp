#include "physics/fault_loader.hpp"

#include <algorithm>
#include <array>
#include <string_view>

#include "physics/scenario.hpp"

namespace divepilot::sil {
namespace {

constexpr std::array<const char*, kFaultKindCount> kKindNames{
    "sensor_dropout", "stuck_value",  "nan_payload", "bias_step", "noise_burst", "bad_crc",     "node_silence",
    "servo_jam",      "servo_slow",   "thruster_loss", "bus_off", "frame_flood", "emcy",        "mission_silence"};

constexpr std::array<const char*, 7> kChannelNames{"depth", "pitch_rate", "pitch", "range", "angle", "speed", "speed"};

// The --no-device names, in FaultNode order.
constexpr std::array<std::string_view, 8> kNodeNames{"pressure", "attitude", "stern-servo", "thruster",
                                                      "echo-down", "echo-ahead", "speed-log", "mission"};

// Stream ids of the faults' random draws: far from the sensors' (100...) and the environment's.
constexpr std::uint64_t kFaultStreamBase = 1000;
constexpr long long kMaxCanId = 0x7FF;

struct ChannelInfo {
  FaultChannel channel;
  const char* unit;  // suffix of bias_<unit> / noise_sd_<unit>
  double max;        // largest bias or noise the frame's range makes meaningful
};

// Limits follow each frame's signal range in hal's message set (pressure: 20 MPa is ~2000 m).
constexpr ChannelInfo kChannels[] = {
    {FaultChannel::depth, "m", 1000.0},     {FaultChannel::pitch_rate, "rad_s", 3.0},
    {FaultChannel::pitch, "rad", 3.1416},   {FaultChannel::range, "m", 200.0},
    {FaultChannel::angle, "rad", 0.6},      {FaultChannel::speed, "rpm", 3000.0},
    {FaultChannel::water_speed, "m_s", 10.0},
};

const ChannelInfo& info(FaultChannel c) noexcept {
  for (const ChannelInfo& i : kChannels) {
    if (i.channel == c) return i;
  }
  return kChannels[0];
}

FaultNode node_of(std::string_view name) {
  for (std::size_t i = 0; i < kNodeNames.size(); ++i) {
    if (kNodeNames[i] == name) return static_cast<FaultNode>(i);
  }
  return FaultNode::none;
}

// Device keys: the seven frame-sending devices, plus the mission computer where the kind allows it.
FaultNode read_node(TomlReader& t, std::string_view key, bool with_mission) {
  const std::string v = with_mission ? t.choice(key, {"pressure", "attitude", "stern-servo", "thruster", "echo-down",
                                                      "echo-ahead", "speed-log", "mission"})
                                     : t.choice(key, {"pressure", "attitude", "stern-servo", "thruster", "echo-down",
                                                      "echo-ahead", "speed-log"});
  return node_of(v);
}

FaultChannel read_channel(TomlReader& t, FaultNode device) {
  switch (device) {
    case FaultNode::pressure: (void)t.choice_or("channel", "depth", {"depth"}); return FaultChannel::depth;
    case FaultNode::attitude:
      return t.choice_or("channel", "pitch_rate", {"pitch_rate", "pitch"}) == "pitch" ? FaultChannel::pitch
                                                                                     : FaultChannel::pitch_rate;
    case FaultNode::echo_down:
    case FaultNode::echo_ahead: (void)t.choice_or("channel", "range", {"range"}); return FaultChannel::range;
    case FaultNode::stern_servo: (void)t.choice_or("channel", "angle", {"angle"}); return FaultChannel::angle;
    case FaultNode::thruster: (void)t.choice_or("channel", "speed", {"speed"}); return FaultChannel::speed;
    case FaultNode::speed_log: (void)t.choice_or("channel", "speed", {"speed"}); return FaultChannel::water_speed;
    case FaultNode::mission:
    case FaultNode::none: break;
  }
  return FaultChannel::none;
}

// The keys each kind takes beside kind, start_s and duration_s. A channel fault's bias/noise key
// carries the channel's unit, so its accepted name is built from the channel.
std::vector<std::string> kind_keys(FaultKind k, FaultChannel c) {
  const std::string unit = c == FaultChannel::none ? "<unit>" : info(c).unit;
  switch (k) {
    case FaultKind::sensor_dropout:
    case FaultKind::stuck_value: return {"device"};
    case FaultKind::nan_payload: return {"device", "channel"};
    case FaultKind::bias_step: return {"device", "channel", "bias_" + unit};
    case FaultKind::noise_burst: return {"device", "channel", "noise_sd_" + unit};
    case FaultKind::bad_crc: return {"device", "fraction"};
    case FaultKind::node_silence: return {"node", "heartbeat_only"};
    case FaultKind::servo_slow: return {"factor"};
    case FaultKind::bus_off: return {"node"};
    case FaultKind::frame_flood: return {"frames_per_s", "ids", "id_range"};
    case FaultKind::emcy: return {"node", "error_code", "error_register"};
    case FaultKind::servo_jam:
    case FaultKind::thruster_loss:
    case FaultKind::mission_silence: return {};
  }
  return {};
}

// Names a key that exists but belongs to another kind before finish() would call it "unknown",
// listing what this kind does take.
void reject_foreign_keys(TomlReader& t, FaultKind k, FaultChannel c) {
  const std::vector<std::string> own = kind_keys(k, c);
  for (const std::string& key : t.keys()) {
    if (key == "kind" || key == "start_s" || key == "duration_s") continue;
    if (std::find(own.begin(), own.end(), key) != own.end()) continue;
    std::string list = "kind, start_s, duration_s";
    for (const std::string& o : own) list += ", " + o;
    t.fail(key, std::string("not a key of a \"") + fault_kind_name(k) + "\" fault", "its keys: " + list);
  }
}

std::uint16_t can_id(TomlReader& t, const char* key, const toml::node* n, std::size_t i) {
  const auto v = n ? n->value<long long>() : std::nullopt;
  if (!n || !n->is_integer() || !v || *v < 0 || *v > kMaxCanId) {
    t.fail(key, "element " + std::to_string(i) + " is not an 11-bit CAN identifier", "integers 0 .. 0x7FF");
  }
  return static_cast<std::uint16_t>(*v);
}

void read_flood(TomlReader& t, FaultSpec& f) {
  f.frames_per_s = t.number("frames_per_s", 0.1, 10000.0);
  const bool list = t.has("ids");
  const bool range = t.has("id_range");
  if (list == range) {
    t.fail(list ? "id_range" : "ids", list ? "given together with ids" : "missing (required)",
           "exactly one of ids = [id, ...] and id_range = [first, last]");
  }
  if (list) {
    const toml::array* a = t.array("ids");
    if (a->empty() || a->size() > 2048) t.fail("ids", "has " + std::to_string(a->size()) + " identifiers", "1 to 2048 identifiers");
    for (std::size_t i = 0; i < a->size(); ++i) f.ids.push_back(can_id(t, "ids", a->get(i), i));
  } else {
    const toml::array* a = t.array("id_range");
    if (a->size() != 2) t.fail("id_range", "not a pair", "[first, last]");
    const std::uint16_t lo = can_id(t, "id_range", a->get(0), 0);
    const std::uint16_t hi = can_id(t, "id_range", a->get(1), 1);
    if (hi < lo) t.fail("id_range", "first above last", "[first, last] with first <= last");
    for (unsigned id = lo; id <= hi; ++id) f.ids.push_back(static_cast<std::uint16_t>(id));
  }
}

FaultSpec read_one(TomlReader& t, double duration_s) {
  FaultSpec f;
  const std::string kind = t.choice("kind", {"sensor_dropout", "stuck_value", "nan_payload", "bias_step", "noise_burst",
                                             "bad_crc", "node_silence", "servo_jam", "servo_slow", "thruster_loss",
                                             "bus_off", "frame_flood", "emcy", "mission_silence"});
  for (std::size_t i = 0; i < kKindNames.size(); ++i) {
    if (kind == kKindNames[i]) f.kind = static_cast<FaultKind>(i);
  }
  const std::string loc = t.location("kind");
  f.where = loc.substr(0, loc.find(": key")) + ": " + t.full_key("").substr(0, t.full_key("").size() - 1);
  f.start_s = t.number("start_s", 0.0, 1e7);
  if (f.start_s >= duration_s) {
    t.fail("start_s", "not before the end of the scenario: the fault would never act",
           "0 .. scenario.duration_s (" + TomlReader::number_text(duration_s) + " s), exclusive");
  }
  if (t.has("duration_s")) {
    const double d = t.number("duration_s", 0.0, 1e7);
    if (d <= 0.0) t.fail("duration_s", "not above 0", "> 0 s (leave it out for a fault that lasts to the end)");
    f.end_s = f.start_s + d;
  }

  // Which device or node, and the channel, first: the accepted keys depend on them.
  const bool channel_kind =
      f.kind == FaultKind::nan_payload || f.kind == FaultKind::bias_step || f.kind == FaultKind::noise_burst;
  switch (f.kind) {
    case FaultKind::sensor_dropout:
    case FaultKind::stuck_value:
    case FaultKind::nan_payload:
    case FaultKind::bias_step:
    case FaultKind::noise_burst: f.node = read_node(t, "device", false); break;
    case FaultKind::bad_crc: f.node = read_node(t, "device", true); break;
    case FaultKind::node_silence:
    case FaultKind::bus_off:
    case FaultKind::emcy: f.node = read_node(t, "node", true); break;
    case FaultKind::mission_silence: f.node = FaultNode::mission; break;
    case FaultKind::servo_jam:
    case FaultKind::servo_slow: f.node = FaultNode::stern_servo; break;
    case FaultKind::thruster_loss: f.node = FaultNode::thruster; break;
    case FaultKind::frame_flood: break;
  }
  if (channel_kind) f.channel = read_channel(t, f.node);
  reject_foreign_keys(t, f.kind, f.channel);

  switch (f.kind) {
    case FaultKind::bias_step: {
      const ChannelInfo& c = info(f.channel);
      f.bias = t.number(std::string("bias_") + c.unit, -c.max, c.max);
      break;
    }
    case FaultKind::noise_burst: {
      const ChannelInfo& c = info(f.channel);
      const std::string key = std::string("noise_sd_") + c.unit;
      f.noise_sd = t.number(key, 0.0, c.max);
      if (f.noise_sd <= 0.0) t.fail(key, "not above 0", "0 < value <= " + TomlReader::number_text(c.max));
      break;
    }
    case FaultKind::bad_crc:
      f.fraction = t.number_or("fraction", 1.0, 0.0, 1.0);
      if (f.fraction <= 0.0) t.fail("fraction", "not above 0", "0 < value <= 1");
      break;
    case FaultKind::node_silence: f.heartbeat_only = t.boolean_or("heartbeat_only", false); break;
    case FaultKind::servo_slow: f.factor = t.number("factor", 1.0, 1000.0); break;
    case FaultKind::emcy:
      f.error_code = static_cast<std::uint16_t>(t.integer("error_code", 0, 0xFFFF));
      // CiA 301 object 0x1001: bit 0 "generic error" is set while any error is present.
      f.error_register = static_cast<std::uint8_t>(t.integer_or("error_register", f.error_code != 0 ? 0x01 : 0x00, 0, 0xFF));
      break;
    case FaultKind::frame_flood: read_flood(t, f); break;
    default: break;
  }
  t.finish();
  return f;
}

}  // namespace

const char* fault_kind_name(FaultKind k) noexcept {
  const auto i = static_cast<std::size_t>(k);
  return i < kKindNames.size() ? kKindNames[i] : "?";
}

const char* fault_node_name(FaultNode n) noexcept {
  const auto i = static_cast<std::size_t>(n);
  return i < kNodeNames.size() ? kNodeNames[i].data() : "none";
}

const char* fault_channel_name(FaultChannel c) noexcept {
  const auto i = static_cast<std::size_t>(c);
  return i < kChannelNames.size() ? kChannelNames[i] : "none";
}

FaultSchedule read_faults(TomlReader& root, double duration_s, std::uint64_t seed) {
  FaultSchedule out;
  std::vector<TomlReader> tables = root.tables("fault");
  for (std::size_t i = 0; i < tables.size(); ++i) {
    FaultSpec f = read_one(tables[i], duration_s);
    f.seed = derived_seed(seed, kFaultStreamBase + i);
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace divepilot::sil
