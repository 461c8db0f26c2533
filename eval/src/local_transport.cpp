#include <cstdlib>
#include <stdexcept>

#include "trackcover/eval/mpi_transport.hpp"
#include "trackcover/eval/transport.hpp"

namespace trackcover::eval {

void LocalTransport::SendRecord(const std::string&) {
  throw std::logic_error("LocalTransport::SendRecord: a single process is rank 0");
}

void LocalTransport::SendDone() {
  throw std::logic_error("LocalTransport::SendDone: a single process is rank 0");
}

void LocalTransport::Abort(int code) {
  std::exit(code);
}

std::unique_ptr<Transport> MakeTransport() {
  if (MpiTransport::LaunchedByLauncher()) return std::make_unique<MpiTransport>();
  return std::make_unique<LocalTransport>();
}

}  // namespace trackcover::eval
