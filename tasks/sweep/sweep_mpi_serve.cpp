// The serving threads of an MPI sweep's ranks other than 0 (sweep_mpi.h's serve_trials): each
// runs the trials rank 0 hands it and sends their records back in batches.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <string>
#include <thread>
#include <vector>

#include "cac/base/error.h"
#include "cac/base/interrupt.h"
#include "cac/tasks/sweep/sweep_mpi.h"
#include "cac/tasks/sweep/sweep_mpi_wire.h"

namespace cac::tasks::mpi {

namespace {

using namespace wire;  // NOLINT(google-build-using-namespace): this file's message vocabulary

// A serving thread sends its records back when it has this much trial time unsent [s], this
// many records, or no queued work left: rank 0 gets a message per ~10 ms or per 32 trials of a
// thread rather than one per trial (and a rank that dies loses at most that much besides its
// running trial), while the dispatcher still sees a window drain well before it is empty (a
// quarter of the smallest window that is not one trial at a time... of kMaxWindow / 2 = 256).
constexpr double kFlushS = 0.01;
constexpr std::size_t kFlushRecords = 32;
// Rank 0 keeps each thread about 50 ms of trials ahead (sweep_mpi.h), so a thread with work
// queued probes for more this often, not once per trial.
constexpr auto kProbeEvery = std::chrono::milliseconds(1);
// Test hook (tests/apps/sweep_mpi_die.sh): rank 1 kills itself with SIGKILL when about to start
// its (K+1)-th trial, to show that a dying rank loses no trial that reached rank 0.
constexpr const char* kKillAfterEnv = "CAC_TEST_MPI_KILL_RANK1_AFTER";

// One serving thread of a rank > 0: a local queue of the indices rank 0 sent, run in order,
// records sent back in batches (kFlushS), until kStop, a signal or a failed trial.
class Server {
 public:
  Server(const CacMpiTransport& mpi, const std::vector<TrialTask>& tasks, int thread,
         const TrialFn& trial, std::atomic<int>& started, int kill_after)
      : mpi_(mpi),
        tasks_(tasks),
        thread_(thread),
        trial_(trial),
        started_(started),
        kill_after_(kill_after),
        outbox_(mpi) {}

  void run() {
    while (true) {
      // With work queued, more is looked for at most once per kProbeEvery: each probe runs the
      // transport's progress engine, several microseconds, against trials of some 20 us.
      if (queue_.empty() || Clock::now() - last_probe_ >= kProbeEvery) {
        take_messages(queue_.empty());
        last_probe_ = Clock::now();
      }
      if (stop_) return finish(Status::Ended, 0, "");
      if (const int sig = interrupt_signal(); sig != 0) {
        return finish(Status::Interrupted, sig, "");
      }
      if (queue_.empty()) continue;
      const auto index = static_cast<std::size_t>(queue_.front());
      if (kill_after_ >= 0 && started_.fetch_add(1) == kill_after_) std::raise(SIGKILL);
      const TrialTask& task = tasks_.at(index);
      try {
        const TrialRecord r = trial_(task);
        queue_.pop_front();
        records_.push_back(pack(index, r));
        unsent_s_ += r.wall_s;
      } catch (const Interrupted& e) {
        return finish(Status::Interrupted, e.signal(), "");
      } catch (const UsageError& e) {
        queue_.pop_front();
        return finish(Status::Usage, 0, trial_name(task) + ": " + e.what(), 1);
      } catch (const std::exception& e) {
        queue_.pop_front();
        return finish(Status::Runtime, 0, trial_name(task) + ": " + e.what(), 1);
      }
      if (queue_.empty() || unsent_s_ >= kFlushS || records_.size() >= kFlushRecords) {
        send(Status::Batch, 0, "", 0);
      }
    }
  }

 private:
  // Moves the messages that arrived into the queue; with `wait`, first waits for one.
  void take_messages(bool wait) {
    const auto t0 = Clock::now();
    bool first = wait;
    while (true) {
      const auto msg = receive<std::int64_t>(mpi_, 0, task_tag(thread_), kCacMpiInt64,
                                             [&] { return !first || interrupt_signal() != 0; });
      if (!msg) break;
      if (msg->size() == 1 && msg->front() == kStop) {
        stop_ = true;
        return;
      }
      // A wait for work that came: the hand-out latency (the first one, at start-up, aside).
      if (first && !first_wait_) {
        waited_s_ += seconds_since(t0);
        ++waits_;
      }
      if (first) first_wait_ = false;
      first = false;
      queue_.insert(queue_.end(), msg->begin(), msg->end());
    }
  }

  void send(Status status, std::int64_t code, const std::string& text, std::int64_t extra_dropped) {
    Header h;
    h.thread = thread_;
    h.status = status;
    h.code = code;
    h.dropped =
        status == Status::Batch ? 0 : static_cast<std::int64_t>(queue_.size()) + extra_dropped;
    h.waited_s = waited_s_;
    h.waits = waits_;
    // Batches go without waiting (the thread runs its next trial meanwhile); the last message
    // after them, once they are sent, so that nothing is in flight when the thread ends.
    if (status == Status::Batch) {
      outbox_.reap();
      outbox_.post(encode(h, records_, text), kCacMpiBytes, 0, kResultTag);
    } else {
      outbox_.drain();
      const std::vector<char> buf = encode(h, records_, text);
      check(mpi_.send(buf.data(), static_cast<int>(buf.size()), kCacMpiBytes, 0, kResultTag),
            "MPI_Send");
    }
    records_.clear();
    unsent_s_ = 0.0;
    waited_s_ = 0.0;
    waits_ = 0;
  }

  // The last message: what finished, and how many taken trials it drops.
  void finish(Status status, std::int64_t code, const std::string& text, std::int64_t failed = 0) {
    send(status, code, text, failed);
  }

  const CacMpiTransport& mpi_;
  const std::vector<TrialTask>& tasks_;
  const int thread_;
  const TrialFn& trial_;
  std::atomic<int>& started_;
  const int kill_after_;
  std::deque<std::int64_t> queue_;
  std::vector<Packed> records_;  // finished, not yet sent
  double unsent_s_ = 0.0;
  double waited_s_ = 0.0;
  std::int64_t waits_ = 0;
  bool stop_ = false;
  bool first_wait_ = true;
  Clock::time_point last_probe_{};
  Outbox<char> outbox_;  // batches in flight
};

}  // namespace

void serve_trials(const Job& job, const SweepPlan& plan, int threads, const TrialFn& trial) {
  const std::vector<TrialTask> tasks = make_tasks(plan);
  const char* kill = std::getenv(kKillAfterEnv);
  const int kill_after = (kill != nullptr && job.rank() == 1) ? std::atoi(kill) : -1;
  std::atomic<int> started{0};
  std::vector<std::jthread> pool;
  pool.reserve(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back(
        [&, t] { Server(job.transport(), tasks, t, trial, started, kill_after).run(); });
  }
}

}  // namespace cac::tasks::mpi
