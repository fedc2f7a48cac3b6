// The sweep over MPI ranks: rank 0 runs the sweep engine with its own worker threads plus one
// dispatcher thread that keeps every thread of every other rank supplied with batches of
// trials; the other ranks run them and send their records back in batches.
// Messages: to a serving thread, an array of canonical indices (or kStop alone); back to rank 0,
// on one tag from every rank, a byte buffer: a header, packed records, then an error's text.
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
#include <deque>
#include <thread>
#include <vector>

#include "cac/base/error.h"
#include "cac/base/interrupt.h"
#include "cac/tasks/sweep/mpi_load.h"

namespace cac::tasks::mpi {

namespace {

using Clock = std::chrono::steady_clock;

constexpr std::int64_t kStop = -1;  // sent alone: end this serving thread
// Poll pauses while waiting for a message: short at first (a quick trial's record is back in
// microseconds), growing to a millisecond so that idle waiting costs no CPU. Blocking MPI
// calls would spin at 100% and take a core from the trials.
constexpr auto kFirstPoll = std::chrono::microseconds(20);
constexpr auto kLongestPoll = std::chrono::microseconds(1000);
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
// A serving thread sends its records back when it has this much trial time unsent [s], this
// many records, or no queued work left: rank 0 gets a message per ~10 ms or per 32 trials of a
// thread rather than one per trial (and a rank that dies loses at most that much besides its
// running trial), while the dispatcher still sees a window drain well before it is empty (a
// quarter of the smallest window that is not one trial at a time... of kMaxWindow / 2 = 256).
constexpr double kFlushS = 0.01;
constexpr std::size_t kFlushRecords = 32;
// The weight of the newest trial in a thread's mean trial time (a slow exponential average:
// trial lengths vary by orders of magnitude, and the window needs only their scale).
constexpr double kMeanWeight = 0.1;
// After SIGINT or SIGTERM, rank 0 waits at most this long [s] for the other ranks' last records
// (they got the signal too and stop within an epoch); then it writes DIR and exits, within the
// grace before SIGKILL: 1 s when mpirun itself got the signal (Open MPI's
// odls_base_sigkill_timeout), Slurm's KillWait (30 s by default) under srun.
constexpr double kSignalDrainS = 0.5;
// Test hook (tests/apps/sweep_mpi_die.sh): rank 1 kills itself with SIGKILL when about to start
// its (K+1)-th trial, to show that a dying rank loses no trial that reached rank 0.
constexpr const char* kKillAfterEnv = "CAC_TEST_MPI_KILL_RANK1_AFTER";

constexpr int kResultTag = 1;
int task_tag(int thread) { return 2 * thread + 2; }  // thread t receives its tasks on this tag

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

Packed pack(std::size_t index, const TrialRecord& r) {
  return {static_cast<std::int64_t>(index),
          static_cast<std::int64_t>(r.outcome),
          r.epochs_to_success.has_value() ? 1 : 0,
          r.epochs_to_success.value_or(0),
          r.epochs,
          r.steps,
          std::bit_cast<std::int64_t>(r.wall_s)};
}

TrialRecord unpack(const Packed& p) {
  TrialRecord r;
  r.outcome = static_cast<TrialOutcome>(p[1]);
  if (p[2] != 0) r.epochs_to_success = static_cast<int>(p[3]);
  r.epochs = static_cast<int>(p[4]);
  r.steps = p[5];
  r.wall_s = std::bit_cast<double>(p[6]);
  return r;
}

// Every call of the plugin's table returns 0 on success.
void check(int rc, const char* what) {
  if (rc != 0) throw RuntimeFailure(std::string("MPI: ") + what + " failed");
}

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The byte buffer of a result message.
std::vector<char> encode(const Header& h, const std::vector<Packed>& records,
                         const std::string& text) {
  std::vector<char> out(sizeof(Header) + records.size() * sizeof(Packed) + text.size());
  Header head = h;
  head.records = static_cast<std::int64_t>(records.size());
  head.text_bytes = static_cast<std::int64_t>(text.size());
  std::memcpy(out.data(), &head, sizeof(Header));
  if (!records.empty()) {
    std::memcpy(out.data() + sizeof(Header), records.data(), records.size() * sizeof(Packed));
  }
  if (!text.empty()) {
    std::memcpy(out.data() + sizeof(Header) + records.size() * sizeof(Packed), text.data(),
                text.size());
  }
  return out;
}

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
        kill_after_(kill_after) {}

  void run() {
    while (true) {
      take_messages(queue_.empty());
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
    const std::vector<char> buf = encode(h, records_, text);
    check(mpi_.send(buf.data(), static_cast<int>(buf.size()), kCacMpiBytes, 0, kResultTag),
          "MPI_Send");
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
};

// Rank 0's view of one serving thread of another rank.
struct Slot {
  int rank = 0;
  int thread = 0;
  std::size_t outstanding = 0;  // sent, not yet reported finished or dropped
  double mean_s = -1.0;         // its mean trial time [s]; < 0 until its first record
  bool stop_sent = false;
  bool ended = false;
};

struct Sending {
  std::vector<std::int64_t> data;
  CacMpiRequest* request = nullptr;  // the plugin's, until test or wait frees it
};

// Rank 0's dispatcher: a Worker of the sweep engine that stands for every thread of the other
// ranks, so the messages cost one thread on rank 0 however many ranks there are.
class Dispatcher {
 public:
  Dispatcher(const Job& job, int threads_per_rank, SweepCosts& costs)
      : mpi_(job.transport()), costs_(costs) {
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
      complete_sends();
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
    for (Sending& s : sending_) mpi_.wait(s.request);
    sending_.clear();
  }

 private:
  std::size_t window_of(const Slot& s) const {
    if (s.mean_s <= 0.0) return 1;  // unknown: one trial, whose record tells
    const double w = std::ceil(kQueuedS / s.mean_s) + (s.mean_s < kPrefetchBelowS ? 1.0 : 0.0);
    return static_cast<std::size_t>(std::clamp(w, 1.0, static_cast<double>(kMaxWindow)));
  }

  void send(const Slot& s, std::vector<std::int64_t> data) {
    sending_.push_back({std::move(data), nullptr});
    Sending& out = sending_.back();
    const int rc = mpi_.isend(out.data.data(), static_cast<int>(out.data.size()), kCacMpiInt64,
                              s.rank, task_tag(s.thread), &out.request);
    if (rc != 0) sending_.pop_back();
    check(rc, "MPI_Isend");
    ++costs_.messages;
  }

  void complete_sends() {
    while (!sending_.empty()) {
      int done = 0;
      check(mpi_.test(sending_.front().request, &done), "MPI_Test");
      if (done == 0) return;
      sending_.pop_front();
    }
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
  std::deque<Sending> sending_;  // Isends not yet complete, in order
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

Job::~Job() { mpi_.finalize(); }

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
