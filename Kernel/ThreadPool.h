#pragma once
// A fixed pool of worker threads for the time step's parallel loops. Work is handed out in chunks
// in order; which thread takes a chunk never changes a result (the loops write disjoint slots).
// Waiting threads spin briefly, then yield, then sleep, so a loaded machine is not flooded with
// spinning threads (OpenMP's default barriers degrade badly there).
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace dpm {

class ThreadPool {
 public:
  explicit ThreadPool(int threads = 1);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return int(workers_.size()) + 1; }

  // Calls body(begin, end, worker) for chunks [begin, end) covering [0, n); worker in [0, size()).
  // Returns when every chunk is done. Runs inline when the pool has one thread.
  template <class Body>
  void parallelFor(std::size_t n, std::size_t chunk, Body&& body) {
    if (workers_.empty() || n <= chunk) {
      if (n > 0) body(std::size_t(0), n, 0);
      return;
    }
    next_.store(0, std::memory_order_relaxed);
    run([&, n, chunk](int worker) {
      for (;;) {
        const std::size_t begin = next_.fetch_add(chunk, std::memory_order_relaxed);
        if (begin >= n) break;
        body(begin, std::min(n, begin + chunk), worker);
      }
    });
  }

 private:
  void run(const std::function<void(int)>& job);
  void workerLoop(int worker);

  std::vector<std::thread> workers_;
  const std::function<void(int)>* job_ = nullptr;
  std::atomic<std::size_t> next_{0};
  std::atomic<unsigned long> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<int> sleepers_{0};
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
};

}  // namespace dpm
