// The sweep over MPI ranks: rank 0 runs the sweep engine with its own worker threads plus one
// dispatcher thread that keeps every thread of every other rank supplied with batches of
// trials; the other ranks run them and send their records back in batches.
// Messages: to a serving thread, an array of canonical indices (or kStop alone); back to rank 0,
// on one tag from every rank, a byte buffer: a header, packed records, then an error's text
// (sweep_mpi_wire.h). The other ranks' serving threads are in sweep_mpi_serve.cpp.
#include "cac/tasks/sweep/sweep_mpi.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include "cac/base/error.h"
#include "cac/base/interrupt.h"
#include "cac/tasks/sweep/mpi_load.h"
#include "cac/tasks/sweep/sweep_mpi_wire.h"

namespace cac::tasks::mpi {

namespace {

using namespace wire;  // NOLINT(google-build-using-namespace): this file's message vocabulary

// Work queued per remote thread [s of trial time]: enough that a thread never waits for rank 0
// while the dispatcher sleeps its longest poll and the messages travel (about 1-2 ms, so 25x
// margin), small enough that the tail of the sweep stays balanced (each thread holds at most
// this much besides its running trial when the queue runs dry). The window is this over the
// thread's mean trial time, in trials; more is sent when half of it is left.
constexpr double kQueuedS = 0.05;
constexpr std::size_t kMaxWindow = 512;  // 4 KiB of indices: one eager message
// A thread whose trials are shorter than this [s] gets one more trial queued besides the window,
// so that a hand-out's round trip (1-2 ms on an idle machine, tens of ms on a loaded one)
// overlaps a running trial; longer trials go one at a time, since a queued one could leave its
// thread's rank busy at the end of the sweep for its whole length while others idle.
constexpr double kPrefetchBelowS = 1.0;
// The weight of the newest trial in a thread's mean trial time (a slow exponential average:
// trial lengths vary by orders of magnitude, and the window needs only their scale).
constexpr double kMeanWeight = 0.1;
// After SIGINT or SIGTERM, rank 0 waits at most this long [s] for the other ranks' last records
// (they got the signal too and stop within an epoch); then it writes DIR and exits, within the
// grace before SIGKILL: 1 s when mpirun itself got the signal (Open MPI's
// odls_base_sigkill_timeout), Slurm's KillWait (30 s by default) under srun.
constexpr double kSignalDrainS = 0.5;

// Rank 0's view of one serving thread of another rank.
struct Slot {
  int rank = 0;
  int thread = 0;
  std::size_t outstanding = 0;  // sent, not yet reported finished or dropped
  double mean_s = -1.0;         // its mean trial time [s]; < 0 until its first record
  bool stop_sent = false;
  bool ended = false;
};

// Rank 0's dispatcher: a Worker of the sweep engine that stands for every thread of the other
// ranks, so the messages cost one thread on rank 0 however many ranks there are.
class Dispatcher {
 public:
  Dispatcher(const Job& job, int threads_per_rank, SweepCosts& costs)
      : mpi_(job.transport()), costs_(costs), outbox_(job.transport()) {
    for (int r = 1; r < job.size(); ++r) {
      for (int t = 0; t < threads_per_rank; ++t) slots_.push_back({r, t});
    }
    threads_per_rank_ = threads_per_rank;
  }

  void run(TrialQueue& queue) {
    auto pause = kFirstPoll;
    std::optional<Clock::time_point> signal_seen;
    while (true) {
      const auto t0 = Clock::now();
      bool progressed = receive_results(queue);
      outbox_.reap();
      const bool stopping = queue.stopping();
      if (stopping && !signal_seen && interrupt_signal() != 0) signal_seen = Clock::now();
      bool all_ended = true;
      for (Slot& s : slots_) {
        if (s.ended) continue;
        all_ended = false;
        if (s.stop_sent) continue;
        if (stopping) {
          send(s, {kStop});
          s.stop_sent = true;
          progressed = true;
          continue;
        }
        const std::size_t window = window_of(s);
        if (s.outstanding > window / 2) continue;
        std::vector<std::size_t> more = queue.take(window - s.outstanding);
        if (more.empty()) {
          if (s.outstanding == 0) {
            send(s, {kStop});
            s.stop_sent = true;
          }
          continue;
        }
        send(s, std::vector<std::int64_t>(more.begin(), more.end()));
        s.outstanding += more.size();
        progressed = true;
      }
      costs_.dispatch_busy_s += seconds_since(t0);
      if (all_ended) break;
      if (signal_seen &&
          std::chrono::duration<double>(Clock::now() - *signal_seen).count() > kSignalDrainS) {
        // The others did not answer in time: their trials run again on --resume.
        for (Slot& s : slots_) {
          if (!s.ended) queue.dropped(s.outstanding);
        }
        break;
      }
      if (progressed) {
        pause = kFirstPoll;
      } else {
        std::this_thread::sleep_for(pause);
        pause = std::min(pause * 2, kLongestPoll);
      }
    }
    outbox_.drain();
  }

 private:
  std::size_t window_of(const Slot& s) const {
    if (s.mean_s <= 0.0) return 1;  // unknown: one trial, whose record tells
    const double w = std::ceil(kQueuedS / s.mean_s) + (s.mean_s < kPrefetchBelowS ? 1.0 : 0.0);
    return static_cast<std::size_t>(std::clamp(w, 1.0, static_cast<double>(kMaxWindow)));
  }

  void send(const Slot& s, std::vector<std::int64_t> data) {
    outbox_.post(std::move(data), kCacMpiInt64, s.rank, task_tag(s.thread));
    ++costs_.messages;
  }

  bool receive_results(TrialQueue& queue) {
    bool any = false;
    while (true) {
      int flag = 0;
      int sender = 0;
      int n = 0;
      check(mpi_.iprobe(kCacMpiAnySource, kResultTag, kCacMpiBytes, &flag, &sender, &n),
            "MPI_Iprobe");
      if (flag == 0) return any;
      any = true;
      std::vector<char> buf(static_cast<std::size_t>(n));
      check(mpi_.recv(buf.data(), n, kCacMpiBytes, sender, kResultTag), "MPI_Recv");
      ++costs_.messages;
      handle(queue, sender, buf);
    }
  }

  void handle(TrialQueue& queue, int rank, const std::vector<char>& buf) {
    Header h;
    std::memcpy(&h, buf.data(), sizeof(Header));
    Slot& s =
        slots_.at(static_cast<std::size_t>(rank - 1) * static_cast<std::size_t>(threads_per_rank_) +
                  static_cast<std::size_t>(h.thread));
    costs_.handouts += h.waits;
    costs_.handout_wait_s += h.waited_s;
    for (std::int64_t i = 0; i < h.records; ++i) {
      Packed p{};
      std::memcpy(p.data(),
                  buf.data() + sizeof(Header) + static_cast<std::size_t>(i) * sizeof(Packed),
                  sizeof(Packed));
      const TrialRecord r = unpack(p);
      --s.outstanding;
      costs_.remote_run_s += r.wall_s;
      ++costs_.remote_trials;
      s.mean_s = s.mean_s < 0.0 ? r.wall_s : s.mean_s + kMeanWeight * (r.wall_s - s.mean_s);
      try {
        queue.finished(static_cast<std::size_t>(p[0]), r);
      } catch (...) {
        queue.fail(std::current_exception());
      }
    }
    if (h.status == Status::Batch) return;
    // Its last message: what it held and did not run (counted here, which also covers a batch
    // sent after it stopped and never received) is left for --resume.
    s.ended = true;
    queue.dropped(s.outstanding);
    s.outstanding = 0;
    const std::string text(
        buf.data() + sizeof(Header) + static_cast<std::size_t>(h.records) * sizeof(Packed),
        static_cast<std::size_t>(h.text_bytes));
    if (h.status == Status::Interrupted) {
      queue.fail(std::make_exception_ptr(Interrupted(static_cast<int>(h.code))));
    } else if (h.status == Status::Usage) {
      queue.fail(std::make_exception_ptr(UsageError(text)));
    } else if (h.status == Status::Runtime) {
      queue.fail(std::make_exception_ptr(RuntimeFailure(text)));
    }
  }

  const CacMpiTransport& mpi_;
  SweepCosts& costs_;
  std::vector<Slot> slots_;
  int threads_per_rank_ = 1;
  Outbox<std::int64_t> outbox_;
};

}  // namespace

bool launched_by_mpi() {
  // mpirun sets OMPI_COMM_WORLD_SIZE; srun --mpi=pmix sets PMIX_RANK.
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr;
}

Job::Job() : mpi_(load_transport()) {
  const int rc = mpi_.init(&rank_, &size_);
  if (rc == kCacMpiNoThreadMultiple) {
    throw RuntimeFailure("MPI: the library does not support MPI_THREAD_MULTIPLE");
  }
  check(rc, "MPI_Init_thread");
}

Job::~Job() { finalize(); }

void Job::finalize() {
  if (finalized_) return;
  finalized_ = true;
  mpi_.finalize();
}

std::string Job::broadcast(const std::string& text) const {
  std::int64_t n = static_cast<std::int64_t>(text.size());
  check(mpi_.broadcast(&n, 1, kCacMpiInt64), "MPI_Bcast");
  std::string out = rank_ == 0 ? text : std::string(static_cast<std::size_t>(n), '\0');
  check(mpi_.broadcast(out.data(), static_cast<int>(n), kCacMpiBytes), "MPI_Bcast");
  return out;
}

SweepRun coordinate(const Job& job, const SweepPlan& plan, SweepOptions options,
                    int threads_per_rank, const TrialFn& trial) {
  options.threads = threads_per_rank * job.size();
  SweepCosts dispatch_costs;
  bool dispatched = false;
  std::vector<Worker> workers(static_cast<std::size_t>(threads_per_rank), trial_worker(trial));
  if (job.size() > 1) {
    workers.emplace_back([&](TrialQueue& queue) {
      dispatched = true;
      Dispatcher(job, threads_per_rank, dispatch_costs).run(queue);
    });
  }
  const auto add_costs = [&](SweepRun& run) {
    run.costs.dispatch_busy_s = dispatch_costs.dispatch_busy_s;
    run.costs.messages = dispatch_costs.messages;
    run.costs.handouts = dispatch_costs.handouts;
    run.costs.handout_wait_s = dispatch_costs.handout_wait_s;
    run.costs.remote_run_s = dispatch_costs.remote_run_s;
    run.costs.remote_trials = dispatch_costs.remote_trials;
  };
  try {
    SweepRun run = run_sweep(plan, options, workers);
    add_costs(run);
    return run;
  } catch (...) {
    if (!dispatched) {
      // The sweep stopped before any trial was handed out (DIR refused, the lock taken):
      // the other ranks still wait for work.
      for (int r = 1; r < job.size(); ++r) {
        for (int t = 0; t < threads_per_rank; ++t) {
          const std::int64_t stop = kStop;
          job.transport().send(&stop, 1, kCacMpiInt64, r, task_tag(t));
        }
      }
    }
    throw;
  }
}

}  // namespace cac::tasks::mpi
