// The messages between the ranks of an MPI sweep (sweep_mpi.cpp's dispatcher on rank 0,
// sweep_mpi_serve.cpp's serving threads on the others): tags, the result header, packed
// records, and a receive that polls without spinning.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cac/tasks/sweep/mpi_transport.h"
#include "cac/tasks/sweep/sweep.h"

namespace cac::tasks::mpi::wire {

using Clock = std::chrono::steady_clock;

constexpr std::int64_t kStop = -1;  // sent alone: end this serving thread
// Poll pauses while waiting for a message: short at first (a quick trial's record is back in
// microseconds), growing to a millisecond so that idle waiting costs no CPU. Blocking MPI
// calls would spin at 100% and take a core from the trials.
constexpr auto kFirstPoll = std::chrono::microseconds(20);
constexpr auto kLongestPoll = std::chrono::microseconds(1000);

constexpr int kResultTag = 1;
inline int task_tag(int thread) {
  return 2 * thread + 2;
}  // thread t receives its tasks on this tag

enum class Status : std::int64_t {
  Batch = 0,        // records; the thread goes on
  Ended = 1,        // records, then it ended on kStop, dropping `dropped` queued trials
  Interrupted = 2,  // records, then a signal stopped it (`code` = the signal)
  Usage = 3,        // records, then a trial threw UsageError (text follows)
  Runtime = 4,      // records, then a trial threw anything else (text follows)
};

struct Header {
  std::int64_t thread = 0;
  Status status = Status::Batch;
  std::int64_t records = 0;
  std::int64_t dropped = 0;
  std::int64_t code = 0;
  std::int64_t text_bytes = 0;
  // Time the thread waited with nothing to run before work came [s, since its last message],
  // and how many such waits.
  double waited_s = 0.0;
  std::int64_t waits = 0;
};

// A TrialRecord and its canonical index as integers; wall_s travels as its bits.
constexpr std::size_t kRecordWords = 7;
using Packed = std::array<std::int64_t, kRecordWords>;

// Packs a record with its canonical index; unpack reads it back.
Packed pack(std::size_t index, const TrialRecord& r);
TrialRecord unpack(const Packed& p);

// Every call of the plugin's table returns 0 on success.
void check(int rc, const char* what);

double seconds_since(Clock::time_point t);

// The byte buffer of a result message.
std::vector<char> encode(const Header& h, const std::vector<Packed>& records,
                         const std::string& text);

// Receives, without spinning, the next message from `source` on `tag` as `T`s, or nothing if
// `give_up()` says so first.
template <class T, class GiveUp>
std::optional<std::vector<T>> receive(const CacMpiTransport& mpi, int source, int tag, int type,
                                      GiveUp give_up) {
  int flag = 0;
  int sender = 0;
  int n = 0;
  auto pause = kFirstPoll;
  while (true) {
    check(mpi.iprobe(source, tag, type, &flag, &sender, &n), "MPI_Iprobe");
    if (flag != 0) break;
    if (give_up()) return std::nullopt;
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, kLongestPoll);
  }
  std::vector<T> data(static_cast<std::size_t>(n));
  check(mpi.recv(data.data(), n, type, sender, tag), "MPI_Recv");
  return data;
}

// Messages sent without waiting (MPI_Isend), each buffer kept until its send completed: a
// blocking MPI_Send spins in the transport until the receiver takes the message, which is up
// to a poll pause of the other side's (kLongestPoll) per message.
template <class T>
class Outbox {
 public:
  explicit Outbox(const CacMpiTransport& mpi) : mpi_(mpi) {}
  ~Outbox() { drain(); }
  Outbox(const Outbox&) = delete;
  Outbox& operator=(const Outbox&) = delete;
  Outbox(Outbox&&) = delete;
  Outbox& operator=(Outbox&&) = delete;

  void post(std::vector<T> data, int type, int dest, int tag) {
    sending_.push_back({std::move(data), nullptr});
    Sending& out = sending_.back();
    const int rc = mpi_.isend(out.data.data(), static_cast<int>(out.data.size()), type, dest, tag,
                              &out.request);
    if (rc != 0) sending_.pop_back();
    check(rc, "MPI_Isend");
  }
  // Frees the buffers of the sends that completed, in order.
  void reap() {
    while (!sending_.empty()) {
      int done = 0;
      check(mpi_.test(sending_.front().request, &done), "MPI_Test");
      if (done == 0) return;
      sending_.pop_front();
    }
  }
  // Waits for every send.
  void drain() {
    for (Sending& s : sending_) mpi_.wait(s.request);
    sending_.clear();
  }

 private:
  struct Sending {
    std::vector<T> data;
    CacMpiRequest* request = nullptr;  // the plugin's, until test or wait frees it
  };
  const CacMpiTransport& mpi_;
  std::deque<Sending> sending_;  // in the order posted (a deque never moves its elements)
};

}  // namespace cac::tasks::mpi::wire
