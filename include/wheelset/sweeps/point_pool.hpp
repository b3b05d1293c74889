#pragma once
// The worker pool of every sweep (map, tolerance, Monte Carlo): independent points
// 0..count-1, handed out one at a time from an atomic counter to a pool of threads, so a
// slow point (near v_cr) does not hold up the others. Each point writes only its own result
// slot, so results do not depend on the thread count or the order in which points finish.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <thread>
#include <vector>

namespace wheelset::sweeps {

// Progress callback (done, total); called from the worker threads: must be thread-safe.
using PointProgress = std::function<void(std::size_t, std::size_t)>;

// Runs work(i) for every point i. work returns false if it was stopped before it finished
// (its slot then stays empty); the pool then hands out no more points. When *stop becomes
// true no new point is started. Returns the number of points finished.
template <class Work>
std::size_t run_point_pool(std::size_t count, int threads, const std::atomic<bool>* stop, Work&& work,
                           const PointProgress& progress = {}) {
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> halted{false};
  auto worker = [&]() {
    for (;;) {
      if (halted.load(std::memory_order_relaxed)) return;
      if (stop != nullptr && stop->load(std::memory_order_relaxed)) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= count) return;
      if (!work(i)) {
        halted.store(true, std::memory_order_relaxed);
        return;
      }
      const std::size_t d = done.fetch_add(1) + 1;
      if (progress) progress(d, count);
    }
  };
  const int nt = std::max(1, std::min<int>(threads, static_cast<int>(std::max<std::size_t>(count, 1))));
  std::vector<std::thread> pool;
  for (int k = 1; k < nt; ++k) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return done.load();
}

// The seam between a sweep and where its points run: a batch of points 0..count-1, point i
// computed by compute(i) into its record (std::nullopt if it was stopped). A sweep may run
// several batches in turn (the tolerance search's stages), each depending on the records of
// the ones before. ThreadPointRunner runs them on this process's threads; a front end may
// pass a runner that spreads them over MPI ranks or keeps a checkpoint (study/sweep_run.hpp).
template <class Record>
class PointRunner {
 public:
  using Compute = std::function<std::optional<Record>(std::size_t)>;
  virtual ~PointRunner() = default;
  // Sets records to count slots and fills the finished ones; returns their number.
  // progress (may be empty) gets (finished, count).
  virtual std::size_t run(std::size_t count, const Compute& compute, std::vector<std::optional<Record>>& records,
                          const PointProgress& progress) = 0;
};

template <class Record>
class ThreadPointRunner final : public PointRunner<Record> {
 public:
  ThreadPointRunner(int threads, const std::atomic<bool>* stop) : threads_(threads), stop_(stop) {}
  std::size_t run(std::size_t count, const typename PointRunner<Record>::Compute& compute,
                  std::vector<std::optional<Record>>& records, const PointProgress& progress) override {
    records.assign(count, std::nullopt);
    return run_point_pool(count, threads_, stop_, [&](std::size_t i) {
      records[i] = compute(i);
      return records[i].has_value();
    }, progress);
  }

 private:
  int threads_;
  const std::atomic<bool>* stop_;
};

}  // namespace wheelset::sweeps
