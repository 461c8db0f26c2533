#pragma once
// Bounded reading of an input file: at most `max_bytes` + 1 bytes are ever read, through a
// stream, whatever the file is (a regular file, a FIFO, /dev/zero, a file that grows while it is
// read), so no input can make the program read or allocate without bound. The size the file
// system reports is never trusted for that.
#include <cstddef>
#include <string>

namespace trackcover::sim {

struct BoundedRead {
  enum class Status { kOk, kCannotOpen, kCannotRead, kTooLarge };
  Status status = Status::kOk;
  std::string bytes;  // the whole file when kOk
  int error = 0;      // errno for kCannotOpen and kCannotRead, 0 when unknown
};

BoundedRead ReadAtMost(const std::string& path, std::size_t max_bytes);

// "16 MiB" style sizes of byte limits, for messages.
std::string DescribeByteLimit(double bytes);

}  // namespace trackcover::sim
