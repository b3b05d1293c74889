#pragma once
// Where the points of a sweep's batch run (docs/scaling.md): on this process's threads
// (ThreadDistributor), or over the ranks of an MPI job, each with its threads (the MPI front
// end, mpi/). A distributor moves records as text (the point's row of its result file,
// results/*_csv.hpp), so a record computed on another rank reaches the writer unchanged and
// the files do not depend on where a point ran.

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace wheelset::study {

struct PointBatch {
  std::vector<std::size_t> todo;           // the writer: the points to compute (the others ignore it)
  int threads = 1;                         // compute threads of each process
  int writer_threads = -1;                 // under MPI, of rank 0 (0: it only hands out); -1: threads
  const std::atomic<bool>* stop = nullptr; // no new point starts once it is set
  // The record of point i, or std::nullopt if it was stopped; runs on any thread of any process.
  std::function<std::optional<std::string>(std::size_t)> compute;
  // The writer: takes the finished point i, one call at a time.
  std::function<void(std::size_t, std::string)> accept;
};

class PointDistributor {
 public:
  virtual ~PointDistributor() = default;
  // This process collects the records and writes the files (the only process without MPI,
  // rank 0 with it).
  virtual bool writes() const = 0;
  virtual int processes() const = 0;
  // Computes the points of the batch; returns, on the writer, the number accepted. Every
  // process calls it for every batch, in the same order.
  virtual std::size_t run(const PointBatch& batch) = 0;
  // True on every process if ok is true on every process: each validates its input, and a
  // refusal anywhere ends all of them before any point runs.
  virtual bool all_ok(bool ok) = 0;
  // The writer's records reach every process (for a sweep whose next batch depends on them).
  virtual void share(std::vector<std::optional<std::string>>& records) = 0;
};

// Every point on `batch.threads` threads of this process, handed out one at a time
// (sweeps/point_pool.hpp).
class ThreadDistributor final : public PointDistributor {
 public:
  bool writes() const override { return true; }
  int processes() const override { return 1; }
  std::size_t run(const PointBatch& batch) override;
  bool all_ok(bool ok) override { return ok; }
  void share(std::vector<std::optional<std::string>>&) override {}
};

}  // namespace wheelset::study
