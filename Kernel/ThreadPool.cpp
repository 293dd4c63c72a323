#include "Kernel/ThreadPool.h"

#include <algorithm>

namespace dpm {

namespace {
// Spin this many rounds before yielding, and yield this many before sleeping.
constexpr int spinRounds = 200;
constexpr int yieldRounds = 20000;

template <class Ready>
void await(Ready ready) {
  for (int k = 0; k < spinRounds; ++k)
    if (ready()) return;
  while (!ready()) std::this_thread::yield();
}
}  // namespace

ThreadPool::ThreadPool(int threads) : shares_(std::size_t(std::max(1, threads))) {
  for (int w = 1; w < std::max(1, threads); ++w) workers_.emplace_back([this, w] { workerLoop(w); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_.store(true);
    generation_.fetch_add(1);
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::run(const std::function<void(int)>& job) {
  job_ = &job;
  pending_.store(int(workers_.size()), std::memory_order_relaxed);
  {
    std::lock_guard<std::mutex> lock(mutex_);  // pairs with the sleepers' wait
    generation_.fetch_add(1, std::memory_order_release);
  }
  if (sleepers_.load() > 0) wake_.notify_all();
  job(0);
  await([this] { return pending_.load(std::memory_order_acquire) == 0; });
  job_ = nullptr;
}

void ThreadPool::workerLoop(int worker) {
  unsigned long seen = 0;
  for (;;) {
    // wait for the next job: spin, then yield, then sleep
    int rounds = 0;
    while (generation_.load(std::memory_order_acquire) == seen) {
      if (++rounds < spinRounds) continue;
      if (rounds < spinRounds + yieldRounds) {
        std::this_thread::yield();
        continue;
      }
      std::unique_lock<std::mutex> lock(mutex_);
      sleepers_.fetch_add(1);
      wake_.wait(lock, [&] { return generation_.load() != seen; });
      sleepers_.fetch_sub(1);
    }
    seen = generation_.load(std::memory_order_acquire);
    if (stop_.load()) return;
    (*job_)(worker);
    pending_.fetch_sub(1, std::memory_order_release);
  }
}

}  // namespace dpm
