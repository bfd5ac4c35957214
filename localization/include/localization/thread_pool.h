#pragma once
// A small fixed pool for particle-parallel loops: parallel_for splits
// [0, n) into one contiguous chunk per thread (the caller runs chunk 0) and
// returns when all are done. Chunks write disjoint outputs, so the results
// do not depend on the thread count.

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace localization {

class ThreadPool {
 public:
  // threads >= 1; threads - 1 workers are started.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  // Calls chunk(begin, end) over a partition of [0, n); not re-entrant.
  void parallel_for(std::size_t n, const std::function<void(std::size_t, std::size_t)>& chunk);

 private:
  void work(int index);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(std::size_t, std::size_t)>* job_ = nullptr;
  std::size_t job_size_ = 0;
  std::size_t generation_ = 0;  // bumped per job, so each worker runs it once
  int pending_ = 0;
  bool stop_ = false;
};

}  // namespace localization
