#include "trackcover/eval/mpi_transport.hpp"

#include <cstdlib>
#include <stdexcept>

#ifdef TRACKCOVER_HAVE_MPI
#include <mpi.h>
#endif

#include "byte_codec.hpp"
#include "trackcover/sim/output_folders.hpp"

namespace trackcover::eval {
namespace {

#ifndef TRACKCOVER_HAVE_MPI
int LauncherSize() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (const char* value = std::getenv(name)) return std::atoi(value);
  }
  return 1;
}
#endif

#ifdef TRACKCOVER_HAVE_MPI
// Every call goes through the PMPI_ names (the MPI standard's profiling interface, which every
// implementation provides): Ipopt's sequential MUMPS (libmumps_seq, linked for the direct
// planner) exports stub MPI_Init/MPI_Comm_rank/MPI_Finalize that would otherwise shadow Open
// MPI's and make every rank rank 0.
constexpr int kTagRecord = 1;
constexpr int kTagDone = 2;

void Check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI call failed: ") + what);
}
#endif

}  // namespace

bool MpiTransport::Built() {
#ifdef TRACKCOVER_HAVE_MPI
  return true;
#else
  return false;
#endif
}

bool MpiTransport::LaunchedByLauncher() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr ||
         std::getenv("PMI_RANK") != nullptr;
}

MpiTransport::MpiTransport() {
  if (!LaunchedByLauncher()) return;
#ifdef TRACKCOVER_HAVE_MPI
  int provided = 0;
  Check(PMPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  active_ = true;
  if (provided < MPI_THREAD_FUNNELED) {
    throw std::runtime_error("the MPI library does not allow threads (MPI_THREAD_FUNNELED)");
  }
  Check(PMPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
  Check(PMPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
  MPI_Comm local;
  Check(PMPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local),
        "MPI_Comm_split_type");
  Check(PMPI_Comm_size(local, &local_size_), "MPI_Comm_size");
  PMPI_Comm_free(&local);
#else
  if (LauncherSize() > 1) {
    throw sim::InputError(
        "started by an MPI launcher with several ranks, but this trackcover was built without "
        "MPI: install libopenmpi-dev and openmpi-bin and rebuild (every rank would otherwise "
        "run every condition into the same directory)");
  }
#endif
}

MpiTransport::~MpiTransport() {
  if (active_ && !finalized_) Finalize();
}

SetupVerdict MpiTransport::ShareVerdict(const SetupVerdict& verdict) {
  codec::Writer writer;
  writer.U64(static_cast<std::uint64_t>(verdict.status));
  std::vector<std::uint64_t> todo(verdict.todo.begin(), verdict.todo.end());
  writer.U64s(todo);
  const std::string shared_bytes = Broadcast(writer.Take());
  codec::Reader reader(shared_bytes);  // views the bytes: they must outlive it
  SetupVerdict shared;
  shared.status = static_cast<SetupVerdict::Status>(reader.U64());
  for (std::uint64_t c : reader.U64s()) shared.todo.push_back(static_cast<int>(c));
  return shared;
}

std::string MpiTransport::Broadcast(const std::string& text) const {
  if (!active_) return text;
#ifdef TRACKCOVER_HAVE_MPI
  unsigned long long length = root() ? text.size() : 0;
  Check(PMPI_Bcast(&length, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD), "MPI_Bcast");
  std::string out = root() ? text : std::string(length, '\0');
  if (length > 0) {
    Check(PMPI_Bcast(out.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD),
          "MPI_Bcast");
  }
  return out;
#else
  return text;
#endif
}

void MpiTransport::SendRecord([[maybe_unused]] const std::string& payload) {
#ifdef TRACKCOVER_HAVE_MPI
  Check(PMPI_Send(payload.data(), static_cast<int>(payload.size()), MPI_BYTE, 0, kTagRecord,
                  MPI_COMM_WORLD),
        "MPI_Send");
#endif
}

void MpiTransport::SendDone() {
#ifdef TRACKCOVER_HAVE_MPI
  Check(PMPI_Send(nullptr, 0, MPI_BYTE, 0, kTagDone, MPI_COMM_WORLD), "MPI_Send");
#endif
}

std::optional<Transport::Message> MpiTransport::Poll() {
#ifdef TRACKCOVER_HAVE_MPI
  if (!active_) return std::nullopt;
  int flag = 0;
  MPI_Status status;
  Check(PMPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
  if (!flag) return std::nullopt;
  int count = 0;
  Check(PMPI_Get_count(&status, MPI_BYTE, &count), "MPI_Get_count");
  Message message;
  message.source = status.MPI_SOURCE;
  message.done = status.MPI_TAG == kTagDone;
  message.payload.resize(static_cast<std::size_t>(count));
  Check(PMPI_Recv(message.payload.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG,
                  MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv");
  return message;
#else
  return std::nullopt;
#endif
}

void MpiTransport::Finalize() {
  if (!active_ || finalized_) return;
  finalized_ = true;
#ifdef TRACKCOVER_HAVE_MPI
  PMPI_Finalize();
#endif
}

void MpiTransport::Abort(int code) {
#ifdef TRACKCOVER_HAVE_MPI
  if (active_ && !finalized_) PMPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

}  // namespace trackcover::eval
