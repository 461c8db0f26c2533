#pragma once
// How the processes of one Monte-Carlo run talk. Rank 0 owns the output folder and the
// journal; it tells every rank whether the run goes ahead and which conditions are left, the
// other ranks evaluate their share and send each finished condition record back to it. A run
// in one process uses LocalTransport (one rank, nothing sent); MpiTransport spans processes.
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace trackcover::eval {

// Rank 0's verdict after preparing the output folder, shared with every rank.
struct SetupVerdict {
  enum class Status { kGo, kRefused, kFailed };  // refused: bad input (exit 2); failed: exit 1
  Status status = Status::kGo;
  std::vector<int> todo;  // kGo: the conditions still to evaluate, ascending
};

class Transport {
 public:
  virtual ~Transport() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  bool root() const { return rank() == 0; }
  // Ranks sharing this machine's cores, so each sizes its worker pool to its share.
  virtual int ranks_on_this_node() const = 0;

  // Every rank returns rank 0's verdict (the others' argument is ignored).
  virtual SetupVerdict ShareVerdict(const SetupVerdict& verdict) = 0;
  // From a non-root rank to rank 0: one encoded condition record, then done.
  virtual void SendRecord(const std::string& payload) = 0;
  virtual void SendDone() = 0;

  struct Message {
    int source = 0;
    bool done = false;    // the sender has sent all its records
    std::string payload;  // a condition record when !done
  };
  // Rank 0: a waiting message from another rank, if any; never blocks.
  virtual std::optional<Message> Poll() = 0;

  // Ends the conversation; no call but Abort after it. Idempotent.
  virtual void Finalize() = 0;
  // Ends every rank's process (the others would otherwise wait forever for this one).
  [[noreturn]] virtual void Abort(int code) = 0;
};

// One process, threads only.
class LocalTransport final : public Transport {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  int ranks_on_this_node() const override { return 1; }
  SetupVerdict ShareVerdict(const SetupVerdict& verdict) override { return verdict; }
  void SendRecord(const std::string& payload) override;  // logic_error: rank 0 has no root
  void SendDone() override;                              // logic_error, as above
  std::optional<Message> Poll() override { return std::nullopt; }
  void Finalize() override {}
  [[noreturn]] void Abort(int code) override;
};

// MpiTransport when an MPI launcher started this process, otherwise LocalTransport.
std::unique_ptr<Transport> MakeTransport();

}  // namespace trackcover::eval
