#pragma once
// The Monte-Carlo run across processes: rank 0 owns the output directory and the journal, the
// other ranks evaluate their share of the conditions and send each finished record to rank 0.
//
// MPI is joined only when an MPI launcher started this process (mpirun/mpiexec or srun set
// OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_RANK). A plain `trackcover montecarlo` makes no MPI
// call at all: Open MPI's singleton start forks an orted daemon (almost a second here, and it
// fails in sandboxes without usable network interfaces), which a one-machine run should not
// pay for or depend on. Only the main thread calls MPI (MPI_THREAD_FUNNELED).
#include <optional>
#include <string>

namespace trackcover::tools {

class MpiTransport {
 public:
  MpiTransport();   // joins MPI when launched by an MPI launcher; throws if that is impossible
  ~MpiTransport();  // finalises if Finalize was not called
  MpiTransport(const MpiTransport&) = delete;
  MpiTransport& operator=(const MpiTransport&) = delete;

  static bool Built();  // compiled with Open MPI support
  bool active() const { return active_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }
  int ranks_on_this_node() const { return local_size_; }

  // Every rank returns rank 0's `text` (the others' argument is ignored).
  std::string Broadcast(const std::string& text) const;
  // From a non-root rank to rank 0.
  void SendRecord(const std::string& payload) const;
  void SendDone() const;

  struct Message {
    int source = 0;
    bool done = false;    // the sender has sent all its records
    std::string payload;  // a condition record when !done
  };
  // Rank 0: a waiting message from another rank, if any (never blocks).
  std::optional<Message> Poll() const;

  void Finalize();
  [[noreturn]] void Abort(int code) const;

 private:
  bool active_ = false;
  bool finalized_ = false;
  int rank_ = 0;
  int size_ = 1;
  int local_size_ = 1;
};

}  // namespace trackcover::tools
