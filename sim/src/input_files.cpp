#include "trackcover/sim/input_files.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <fstream>

namespace trackcover::sim {

BoundedRead ReadAtMost(const std::string& path, std::size_t max_bytes) {
  BoundedRead result;
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    result.status = BoundedRead::Status::kCannotOpen;
    result.error = errno;
    return result;
  }
  std::array<char, 1 << 16> buffer{};
  while (result.bytes.size() <= max_bytes) {
    // Never more than one byte past the limit: enough to know the file is larger.
    const std::size_t want = std::min(buffer.size(), max_bytes + 1 - result.bytes.size());
    in.read(buffer.data(), static_cast<std::streamsize>(want));
    const std::streamsize got = in.gcount();
    if (got > 0) result.bytes.append(buffer.data(), static_cast<std::size_t>(got));
    if (!in) break;
  }
  if (in.bad()) {  // e.g. a directory: opening succeeds on Linux, reading fails with EISDIR
    result.status = BoundedRead::Status::kCannotRead;
    result.error = errno;
    result.bytes.clear();
    return result;
  }
  if (result.bytes.size() > max_bytes) {
    result.status = BoundedRead::Status::kTooLarge;
    result.bytes.clear();
  }
  return result;
}

std::string DescribeByteLimit(double bytes) {
  char text[32];
  if (bytes >= 1024.0 * 1024.0 * 1024.0) {
    std::snprintf(text, sizeof text, "%g GiB", bytes / (1024.0 * 1024.0 * 1024.0));
  } else if (bytes >= 1024.0 * 1024.0) {
    std::snprintf(text, sizeof text, "%g MiB", bytes / (1024.0 * 1024.0));
  } else {
    std::snprintf(text, sizeof text, "%g bytes", bytes);
  }
  return text;
}

}  // namespace trackcover::sim
