#include "divepilot/hal/can/dbc_writer.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

#include "divepilot/hal/can/bus_load.hpp"
#include "divepilot/hal/can/message_set.hpp"

namespace divepilot::hal::can {
namespace {

// Shortest fixed-notation text that reads back as the same double: 0.01, 20000000, 1099511627775.
std::string number(double v) {
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed);
  return std::string(buf.data(), r.ptr);
}

std::string receivers(std::uint32_t mask) {
  std::string out;
  for (std::size_t i = 0; i < kNodes.size(); ++i) {
    if ((mask & (std::uint32_t{1} << i)) == 0U) continue;
    if (!out.empty()) out += ',';
    out += kNodes[i].name;
  }
  return out.empty() ? std::string("Vector__XXX") : out;
}

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) out += (c == '"') ? '\'' : c;
  return out + "\"";
}

}  // namespace

std::string dbc_text(double cycle_hz) {
  std::string t;
  t += "VERSION \"divepilot\"\n\n";
  t += "NS_ :\n\tNS_DESC_\n\tCM_\n\tBA_DEF_\n\tBA_\n\tVAL_\n\tBA_DEF_DEF_\n\n";
  t += "BS_:\n\n";
  t += "BU_:";
  for (const auto& n : kNodes) {
    t += ' ';
    t += n.name;
  }
  t += "\n\n";
  for (const MessageDefinition* m : kMessageSet) {
    t += "BO_ " + std::to_string(m->cob_id()) + ' ' + std::string(m->name) + ": " + std::to_string(m->dlc) + ' ' +
         std::string(kNodes[m->sender].name) + '\n';
    for (const auto& s : m->signals) {
      t += " SG_ " + std::string(s.name) + " : " + std::to_string(s.start_bit) + '|' + std::to_string(s.length) +
           "@1" + (s.is_signed ? '-' : '+') + " (" + number(s.scale) + ',' + number(s.offset) + ") [" +
           number(s.min) + '|' + number(s.max) + "] " + quoted(s.unit) + ' ' + receivers(m->receivers) + '\n';
    }
    t += '\n';
  }
  t += '\n';
  for (const MessageDefinition* m : kMessageSet) {
    const std::string id = std::to_string(m->cob_id());
    if (!m->comment.empty()) t += "CM_ BO_ " + id + ' ' + quoted(m->comment) + ";\n";
    for (const auto& s : m->signals) {
      if (!s.comment.empty()) t += "CM_ SG_ " + id + ' ' + std::string(s.name) + ' ' + quoted(s.comment) + ";\n";
    }
  }
  t += "BA_DEF_ BO_ \"GenMsgCycleTime\" INT 0 65535;\n";
  t += "BA_DEF_ BO_ \"GenMsgSendType\" STRING ;\n";
  t += "BA_DEF_DEF_ \"GenMsgCycleTime\" 0;\n";
  t += "BA_DEF_DEF_ \"GenMsgSendType\" \"\";\n";
  for (const MessageDefinition* m : kMessageSet) {
    const std::string id = std::to_string(m->cob_id());
    const double fps = frames_per_second(m->rate, cycle_hz);
    if (fps > 0.0) {
      t += "BA_ \"GenMsgCycleTime\" BO_ " + id + ' ' + std::to_string(std::lround(1000.0 / fps)) + ";\n";
    }
    const char* type = m->rate.kind == RateKind::kEveryCycle ? "Sync" : (m->rate.kind == RateKind::kFixedHz ? "Cyclic" : "Event");
    t += "BA_ \"GenMsgSendType\" BO_ " + id + " \"" + type + "\";\n";
  }
  for (const MessageDefinition* m : kMessageSet) {
    for (const auto& s : m->signals) {
      std::string line;
      for (const auto& v : m->value_names) {
        if (v.signal == s.name) line += ' ' + std::to_string(v.value) + ' ' + quoted(v.name);
      }
      if (!line.empty()) t += "VAL_ " + std::to_string(m->cob_id()) + ' ' + std::string(s.name) + line + " ;\n";
    }
  }
  return t;
}

std::string bus_load_report(double bitrate_bps, double cycle_hz) {
  std::string r;
  std::array<char, 160> line{};
  std::snprintf(line.data(), line.size(), "Bus load at %.0f kbit/s, cycle %.0f Hz (worst-case bit stuffing, "
                "classic CAN 2.0A: 8n+47+floor((34+8n-1)/4) bits per frame incl. intermission)\n",
                bitrate_bps / 1000.0, cycle_hz);
  r += line.data();
  std::snprintf(line.data(), line.size(), "  %-28s %6s %4s %5s %7s %9s\n", "frame", "id", "dlc", "bits", "Hz", "bit/s");
  r += line.data();
  for (const MessageDefinition* m : kMessageSet) {
    const double fps = frames_per_second(m->rate, cycle_hz);
    if (fps <= 0.0) continue;
    const auto bits = worst_case_frame_bits(m->dlc);
    std::snprintf(line.data(), line.size(), "  %-28.*s  0x%03X %4u %5u %7.1f %9.0f\n",
                  static_cast<int>(m->name.size()), m->name.data(), static_cast<unsigned>(m->cob_id()),
                  static_cast<unsigned>(m->dlc), static_cast<unsigned>(bits), fps, fps * bits);
    r += line.data();
  }
  const BusLoad load = message_set_bus_load(bitrate_bps, cycle_hz);
  std::snprintf(line.data(), line.size(),
                "  total: %.1f frames/s, %.0f bit/s = %.2f %% of %.0f kbit/s (event frames NMT/EMCY not counted)\n",
                load.frames_per_second, load.bits_per_second, 100.0 * load.utilisation, bitrate_bps / 1000.0);
  r += line.data();
  return r;
}

}  // namespace divepilot::hal::can
