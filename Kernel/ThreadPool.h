#pragma once
// A fixed pool of worker threads for the time step's parallel loops. Work is handed out in chunks;
// which thread takes a chunk never changes a result (the loops write disjoint slots).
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
  // Returns when every chunk is done. Runs inline when the pool has one thread. Each worker starts
  // on its own contiguous share of the chunks (the same share in every loop over the same n, so
  // the data it wrote last step is still in its core's cache), then helps with the others'.
  template <class Body>
  void parallelFor(std::size_t n, std::size_t chunk, Body&& body) {
    if (workers_.empty() || n <= chunk) {
      if (n > 0) body(std::size_t(0), n, 0);
      return;
    }
    const std::size_t chunks = (n + chunk - 1) / chunk, threads = std::size_t(size());
    for (std::size_t w = 0; w < threads; ++w) {
      shares_[w].next.store(chunks * w / threads, std::memory_order_relaxed);
      shares_[w].end = chunks * (w + 1) / threads;
    }
    run([&, n, chunk, chunks, threads](int worker) {
      for (std::size_t k = 0; k < threads; ++k) {  // own share first, then the next ones
        Share& share = shares_[(std::size_t(worker) + k) % threads];
        for (;;) {
          const std::size_t c = share.next.fetch_add(1, std::memory_order_relaxed);
          if (c >= share.end) break;
          body(c * chunk, std::min(n, (c + 1) * chunk), worker);
        }
      }
      (void)chunks;
    });
  }

 private:
  void run(const std::function<void(int)>& job);
  void workerLoop(int worker);

  std::vector<std::thread> workers_;
  const std::function<void(int)>* job_ = nullptr;
  struct alignas(64) Share {  // one worker's chunks [next, end); a cache line each
    std::atomic<std::size_t> next{0};
    std::size_t end = 0;
  };
  std::vector<Share> shares_;
  std::atomic<unsigned long> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<int> sleepers_{0};
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
};

}  // namespace dpm
