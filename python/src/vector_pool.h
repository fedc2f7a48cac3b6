// Worker threads for the vector env: run(n, min_chunk, fn) calls fn(begin, end) over contiguous
// chunks of [0, n), the calling thread taking the first, and returns when all are done. Each
// environment's result depends on that environment alone, so results do not depend on the
// thread count; only the time does.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include <unistd.h>

namespace cac::python {

class ChunkPool {
 public:
  // threads - 1 workers besides the caller. Throws RuntimeFailure naming the count asked and the
  // count started when the system refuses a thread.
  explicit ChunkPool(int threads);
  ~ChunkPool();
  ChunkPool(const ChunkPool&) = delete;
  ChunkPool& operator=(const ChunkPool&) = delete;
  ChunkPool(ChunkPool&&) = delete;
  ChunkPool& operator=(ChunkPool&&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  // At most threads() chunks, none smaller than min_chunk (a chunk too small to pay for waking
  // a thread runs with its neighbour). Rethrows the exception of the lowest chunk that threw,
  // after every chunk ended. In a child process forked after the workers started (they do not
  // exist there), everything runs on the calling thread.
  void run(std::size_t n, std::size_t min_chunk,
           const std::function<void(std::size_t, std::size_t)>& fn);

 private:
  void work(std::size_t worker);
  void stop();  // ends and joins the workers

  std::vector<std::thread> workers_;
  pid_t pid_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable finished_;
  // The current job, guarded by mutex_: a generation count that workers wait to change, its
  // chunk bounds and function, the chunks still running, one error slot per chunk.
  unsigned long generation_ = 0;
  bool stop_ = false;
  std::vector<std::size_t> bounds_;
  const std::function<void(std::size_t, std::size_t)>* job_ = nullptr;
  std::size_t running_ = 0;
  std::vector<std::exception_ptr> errors_;
};

}  // namespace cac::python
