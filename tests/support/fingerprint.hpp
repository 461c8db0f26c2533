#pragma once
// FNV-1a over the bytes of doubles, in the order they are mixed: the golden fingerprints of
// flights (a value recorded once, on an earlier commit, and compared bit for bit).
#include <cstdint>
#include <cstring>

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

}  // namespace trackcover::testing
