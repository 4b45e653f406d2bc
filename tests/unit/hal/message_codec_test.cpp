#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "divepilot/hal/can/message_codec.hpp"
#include "divepilot/hal/can/message_set.hpp"
#include "divepilot/hal/can/signal_codec.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::hal;
using namespace divepilot::hal::can;

namespace {

using Values = std::array<double, kMaxSignalsPerMessage>;

// A valid value for every data signal: its midpoint (rounded to a raw step).
Values midpoints(const MessageDefinition& m) {
  Values v{};
  for (std::size_t i = 0; i < m.signals.size(); ++i) {
    const auto& s = m.signals[i];
    v[i] = s.offset + std::round(((s.min + s.max) / 2 - s.offset) / s.scale) * s.scale;
  }
  return v;
}

std::string where(const MessageDefinition& m, const SignalDefinition& s, const char* what) {
  return std::string(m.name) + "." + std::string(s.name) + " " + what;
}

void check_round_trip(const MessageDefinition& m, std::size_t i, double value, std::uint8_t counter) {
  const auto& s = m.signals[i];
  Values in = midpoints(m);
  in[i] = value;
  CanFrame f{};
  const CodecResult er = encode(m, in, counter, f);
  CHECK_TEXT(er.ok(), where(m, s, to_string(er.status)).c_str());
  UNSIGNED_LONGS_EQUAL(m.cob_id(), f.id);
  UNSIGNED_LONGS_EQUAL(m.dlc, f.dlc);
  Values out{};
  const CodecResult dr = decode(m, f, out);
  CHECK_TEXT(dr.ok(), where(m, s, to_string(dr.status)).c_str());
  for (std::size_t j = 0; j < m.signals.size(); ++j) {
    if (m.signals[j].role != SignalRole::kData) continue;
    DOUBLES_EQUAL_TEXT(in[j], out[j], m.signals[j].scale / 2, where(m, m.signals[j], "round trip").c_str());
  }
}

}  // namespace

TEST_GROUP(MessageCodec){};

// Every signal of every frame at its min and at its max, the others at mid-range; with the alive
// counter at both ends of its range for protected frames.
TEST(MessageCodec, EverySignalOfEveryFrameRoundTripsAtItsLimits) {
  int checked = 0;
  for (const MessageDefinition* m : kMessageSet) {
    for (std::size_t i = 0; i < m->signals.size(); ++i) {
      if (m->signals[i].role != SignalRole::kData) continue;
      check_round_trip(*m, i, m->signals[i].min, 0);
      check_round_trip(*m, i, m->signals[i].max, 15);
      ++checked;
    }
  }
  CHECK(checked >= 40);  // guards against an empty or truncated table
}

TEST(MessageCodec, EverySignalOutsideItsRangeIsRejectedAndNamed) {
  for (const MessageDefinition* m : kMessageSet) {
    for (std::size_t i = 0; i < m->signals.size(); ++i) {
      const auto& s = m->signals[i];
      if (s.role != SignalRole::kData) continue;
      Values in = midpoints(*m);
      CanFrame f{};
      in[i] = s.max + s.scale;
      CodecResult r = encode(*m, in, 0, f);
      ENUMS_EQUAL_INT_TEXT(CodecStatus::kValueRejected, r.status, where(*m, s, "above max").c_str());
      UNSIGNED_LONGS_EQUAL(i, r.signal);
      ENUMS_EQUAL_INT(ValueStatus::kAboveMax, r.value);
      in[i] = s.min - s.scale;
      r = encode(*m, in, 0, f);
      ENUMS_EQUAL_INT(ValueStatus::kBelowMin, r.value);
      in[i] = std::nan("");
      r = encode(*m, in, 0, f);
      ENUMS_EQUAL_INT(ValueStatus::kNotFinite, r.value);
    }
  }
}

// A raw value the bit field can hold but the table forbids (a sensor reporting garbage) is decoded
// and rejected, with the value still visible for the fault log.
TEST(MessageCodec, DecodeRejectsRawValuesOutsideThePhysicalRange) {
  CanFrame f{};
  Values v = midpoints(kSternServoStatus);
  CHECK(encode(kSternServoStatus, v, 0, f).ok());
  Payload d = f.data;
  insert_raw(d, kSternServoStatus.signals[0], 7000);  // 0.7 rad, the table says |angle| <= 0.6
  f.data = d;
  Values out{};
  const CodecResult r = decode(kSternServoStatus, f, out);
  ENUMS_EQUAL_INT(CodecStatus::kValueRejected, r.status);
  UNSIGNED_LONGS_EQUAL(0, r.signal);
  DOUBLES_EQUAL(0.7, out[0], 1e-9);
}

TEST(MessageCodec, SignedExtremesOfTheFieldDecodeWithTheRightSign) {
  CanFrame f{};
  f.id = kAttitude.cob_id();
  f.dlc = kAttitude.dlc;
  Payload d{};
  insert_raw(d, kAttitude.signals[1], -31416);
  f.data = d;
  Values out{};
  CHECK(decode(kAttitude, f, out).ok());
  DOUBLES_EQUAL(-3.1416, out[1], 1e-9);
}

TEST(MessageCodec, WrongIdAndWrongDlcAreRejectedBeforeAnyValue) {
  CanFrame f{};
  Values v = midpoints(kPressure);
  CHECK(encode(kPressure, v, 0, f).ok());
  Values out{};
  f.id = kAttitude.cob_id();
  ENUMS_EQUAL_INT(CodecStatus::kWrongId, decode(kPressure, f, out).status);
  f.id = kPressure.cob_id();
  f.dlc = 6;
  ENUMS_EQUAL_INT(CodecStatus::kWrongDlc, decode(kPressure, f, out).status);
}

TEST(MessageCodec, ProtectedFramesCarryCounterAndCrcAndRejectAnyCorruption) {
  for (const MessageDefinition* m : kMessageSet) {
    if (!m->is_protected()) continue;
    CanFrame f{};
    const Values in = midpoints(*m);
    CHECK(encode(*m, in, 9, f).ok());
    Values out{};
    CHECK(decode(*m, f, out).ok());
    const std::size_t counter = m->index_of("alive_counter");
    DOUBLES_EQUAL(9, out[counter], 0);
    UNSIGNED_LONGS_EQUAL(frame_crc(f.id, f.data, f.dlc), f.data[f.dlc - 1U]);
    for (unsigned bit = 0; bit < 8U * f.dlc; ++bit) {
      CanFrame bad = f;
      bad.data[bit / 8] = static_cast<std::uint8_t>(bad.data[bit / 8] ^ (1U << (bit % 8)));
      ENUMS_EQUAL_INT_TEXT(CodecStatus::kBadCrc, decode(*m, bad, out).status, std::string(m->name).c_str());
    }
  }
}

// The CRC covers the COB-ID: the servo command payload replayed as a thruster command fails.
TEST(MessageCodec, CrcBindsThePayloadToItsId) {
  CanFrame f{};
  const Values in{0.0, 0, 0};
  CHECK(encode(kSternServoCommand, in, 1, f).ok());
  f.id = kThrusterCommand.cob_id();
  Values out{};
  ENUMS_EQUAL_INT(CodecStatus::kBadCrc, decode(kThrusterCommand, f, out).status);
}

TEST(MessageCodec, BytesBeyondTheDlcNeverReachAValue) {
  CanFrame f{};
  const Values in = midpoints(kEchoSounderDown);
  CHECK(encode(kEchoSounderDown, in, 0, f).ok());
  for (std::size_t i = f.dlc; i < 8; ++i) f.data[i] = 0xFF;
  Values out{};
  CHECK(decode(kEchoSounderDown, f, out).ok());
}

TEST(MessageCodec, TableIdsFollowTheCanopenPredefinedConnectionSet) {
  UNSIGNED_LONGS_EQUAL(0x000, kNmt.cob_id());
  UNSIGNED_LONGS_EQUAL(0x080, kSync.cob_id());
  UNSIGNED_LONGS_EQUAL(0x181, kAutopilotStatus.cob_id());
  UNSIGNED_LONGS_EQUAL(0x281, kAutopilotHealth.cob_id());  // TPDO2 of the autopilot
  UNSIGNED_LONGS_EQUAL(0x190, kPressure.cob_id());
  UNSIGNED_LONGS_EQUAL(0x191, kAttitude.cob_id());
  UNSIGNED_LONGS_EQUAL(0x1A0, kSternServoStatus.cob_id());
  UNSIGNED_LONGS_EQUAL(0x1A1, kThrusterStatus.cob_id());
  UNSIGNED_LONGS_EQUAL(0x1B0, kEchoSounderDown.cob_id());
  UNSIGNED_LONGS_EQUAL(0x1B1, kEchoSounderAhead.cob_id());
  UNSIGNED_LONGS_EQUAL(0x192, kSpeedLog.cob_id());
  UNSIGNED_LONGS_EQUAL(0x201, kMissionSetpoint.cob_id());
  UNSIGNED_LONGS_EQUAL(0x220, kSternServoCommand.cob_id());
  UNSIGNED_LONGS_EQUAL(0x221, kThrusterCommand.cob_id());
  UNSIGNED_LONGS_EQUAL(0x301, kMissionMode.cob_id());
  UNSIGNED_LONGS_EQUAL(0x701, kHeartbeats[0].cob_id());
  UNSIGNED_LONGS_EQUAL(0x712, kHeartbeats[7].cob_id());
  UNSIGNED_LONGS_EQUAL(0x740, kHeartbeats[8].cob_id());
  UNSIGNED_LONGS_EQUAL(0x081, kEmergencies[0].cob_id());
  CHECK(find_message(0x220) == &kSternServoCommand);
  CHECK(find_message(0x7FF) == nullptr);
}
