// The vector env's worker threads (see vector_pool.h).
#include "vector_pool.h"

#include <algorithm>
#include <string>
#include <system_error>

#include "cac/base/error.h"

namespace cac::python {

ChunkPool::ChunkPool(int threads) : pid_(getpid()) {
  const auto workers = static_cast<std::size_t>(std::max(threads, 1) - 1);
  workers_.reserve(workers);
  for (std::size_t w = 0; w < workers; ++w) {
    try {
      workers_.emplace_back(&ChunkPool::work, this, w);
    } catch (const std::system_error& e) {
      const std::size_t started = workers_.size() + 1;
      stop();  // the workers that did start
      throw RuntimeFailure("threads: the system refused thread " + std::to_string(started + 1) +
                           " of the " + std::to_string(threads) + " asked (" + e.what() + "); " +
                           std::to_string(started) + " could run");
    }
  }
}

ChunkPool::~ChunkPool() { stop(); }

void ChunkPool::stop() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  const bool forked = getpid() != pid_;  // a forked child has the objects but not the threads
  for (auto& t : workers_) {
    if (!t.joinable()) continue;
    if (forked) {
      t.detach();
    } else {
      t.join();
    }
  }
  workers_.clear();
}

void ChunkPool::run(std::size_t n, std::size_t min_chunk,
                    const std::function<void(std::size_t, std::size_t)>& fn) {
  if (n == 0) return;
  // Without workers no fork can have lost them: no getpid() (a system call, some 0.2 us, a
  // sixth of a one-environment step).
  std::size_t chunks =
      workers_.empty() || getpid() != pid_ ? 1 : static_cast<std::size_t>(threads());
  chunks = std::min(chunks, std::max<std::size_t>(1, n / std::max<std::size_t>(1, min_chunk)));
  if (chunks == 1) {
    fn(0, n);
    return;
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    bounds_.resize(chunks + 1);
    for (std::size_t j = 0; j <= chunks; ++j) bounds_[j] = j * n / chunks;
    job_ = &fn;
    errors_.assign(chunks, nullptr);
    running_ = chunks - 1;
    ++generation_;
  }
  wake_.notify_all();
  std::exception_ptr first;
  try {
    fn(bounds_[0], bounds_[1]);
  } catch (...) {
    first = std::current_exception();
  }
  std::unique_lock<std::mutex> lock(mutex_);
  finished_.wait(lock, [this] { return running_ == 0; });
  job_ = nullptr;
  errors_[0] = first;
  for (const auto& e : errors_) {
    if (e) std::rethrow_exception(e);
  }
}

void ChunkPool::work(std::size_t worker) {
  const std::size_t chunk = worker + 1;  // the caller runs chunk 0
  unsigned long seen = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [this, seen] { return stop_ || generation_ != seen; });
    if (stop_) return;
    seen = generation_;
    if (chunk + 1 >= bounds_.size()) continue;  // this job has fewer chunks than threads
    const std::size_t begin = bounds_[chunk];
    const std::size_t end = bounds_[chunk + 1];
    const auto* job = job_;
    lock.unlock();
    std::exception_ptr error;
    try {
      (*job)(begin, end);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    errors_[chunk] = error;
    if (--running_ == 0) finished_.notify_one();
  }
}

}  // namespace cac::python
