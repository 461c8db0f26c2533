#pragma once
// Exact, portable binary encoding for journal records: integers little-endian whatever the
// host, doubles as their IEEE-754 bit patterns. The reader checks every bound.
#include <bit>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace trackcover::eval::codec {

class Writer {
 public:
  void U64(std::uint64_t v) {
    for (int b = 0; b < 8; ++b) out_.push_back(static_cast<char>((v >> (8 * b)) & 0xff));
  }
  void F64(double v) { U64(std::bit_cast<std::uint64_t>(v)); }
  void Str(std::string_view s) {
    U64(s.size());
    out_.append(s);
  }
  void U64s(const std::vector<std::uint64_t>& values) {
    U64(values.size());
    for (std::uint64_t v : values) U64(v);
  }
  void F64s(const std::vector<double>& values) {
    U64(values.size());
    for (double v : values) F64(v);
  }
  std::string Take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  std::uint64_t U64() {
    Need(8);
    std::uint64_t v = 0;
    for (int b = 0; b < 8; ++b) {
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(in_[pos_ + b])) << (8 * b);
    }
    pos_ += 8;
    return v;
  }
  double F64() { return std::bit_cast<double>(U64()); }
  std::string Str() {
    const std::uint64_t n = Count(1);
    std::string s(in_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  std::vector<std::uint64_t> U64s() {
    std::vector<std::uint64_t> values(Count(8));
    for (std::uint64_t& v : values) v = U64();
    return values;
  }
  std::vector<double> F64s() {
    std::vector<double> values(Count(8));
    for (double& v : values) v = F64();
    return values;
  }
  bool AtEnd() const { return pos_ == in_.size(); }

 private:
  // A length prefix, checked against what is left so a corrupt one cannot allocate wildly.
  std::uint64_t Count(std::uint64_t element_bytes) {
    const std::uint64_t n = U64();
    if (n > (in_.size() - pos_) / element_bytes) throw std::runtime_error("record truncated");
    return n;
  }
  void Need(std::size_t bytes) const {
    if (in_.size() - pos_ < bytes) throw std::runtime_error("record truncated");
  }
  std::string_view in_;
  std::size_t pos_ = 0;
};

}  // namespace trackcover::eval::codec
