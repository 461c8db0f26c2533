#pragma once
// The Monte-Carlo transport across processes, over MPI.
//
// MPI is joined only when an MPI launcher started this process (mpirun/mpiexec or srun set
// OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_RANK): MakeTransport() checks that before making one.
// A plain `trackcover montecarlo` makes no MPI call at all: Open MPI's singleton start forks
// an orted daemon (almost a second here, and it fails in sandboxes without usable network
// interfaces), which a one-machine run should not pay for or depend on. Only the main thread
// calls MPI (MPI_THREAD_FUNNELED).
#include "trackcover/eval/transport.hpp"

namespace trackcover::eval {

class MpiTransport final : public Transport {
 public:
  // Joins MPI; throws sim::InputError when launched with several ranks by a build without MPI.
  MpiTransport();
  ~MpiTransport() override;  // finalises if Finalize was not called
  MpiTransport(const MpiTransport&) = delete;
  MpiTransport& operator=(const MpiTransport&) = delete;

  static bool Built();               // compiled with Open MPI support
  static bool LaunchedByLauncher();  // an MPI launcher's variables are set

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  int ranks_on_this_node() const override { return local_size_; }
  SetupVerdict ShareVerdict(const SetupVerdict& verdict) override;
  void SendRecord(const std::string& payload) override;
  void SendDone() override;
  std::optional<Message> Poll() override;
  void Finalize() override;
  [[noreturn]] void Abort(int code) override;

 private:
  std::string Broadcast(const std::string& bytes) const;  // rank 0's bytes to every rank

  bool active_ = false;
  bool finalized_ = false;
  int rank_ = 0;
  int size_ = 1;
  int local_size_ = 1;
};

}  // namespace trackcover::eval
