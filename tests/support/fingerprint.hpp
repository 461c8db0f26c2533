#pragma once
// FNV-1a over the bytes of doubles, in the order they are mixed: the golden fingerprints of
// flights (a value recorded once, on an earlier commit, and compared bit for bit).
#include <cstdint>
#include <cstring>

#include "trackcover/sim/mission.hpp"

namespace trackcover::testing {

class Fingerprinter {
 public:
  void Mix(double value) {
    unsigned char bytes[sizeof(double)];
    std::memcpy(bytes, &value, sizeof value);
    for (unsigned char b : bytes) hash_ = (hash_ ^ b) * 1099511628211ULL;
  }
  std::uint64_t Value() const { return hash_; }

 private:
  std::uint64_t hash_ = 1469598103934665603ULL;
};

// Every double of a mission's record: vehicle states, target positions, detections, contacts.
inline std::uint64_t MissionFingerprint(const sim::MissionRecord& record) {
  Fingerprinter hash;
  for (const auto& step : record.vehicle_states) {
    for (const auto& s : step) {
      for (double v : s) hash.Mix(v);
    }
  }
  for (const auto& step : record.target_positions) {
    for (const auto& x : step) hash.Mix(x.x()), hash.Mix(x.y());
  }
  for (const auto& e : record.detections) hash.Mix(e.time), hash.Mix(e.sensor);
  for (const auto& e : record.contacts) hash.Mix(e.time), hash.Mix(e.vehicle), hash.Mix(e.other);
  return hash.Value();
}

}  // namespace trackcover::testing
