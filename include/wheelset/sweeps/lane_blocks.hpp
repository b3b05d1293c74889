#pragma once
// Where the points of one batch of a sweep meet the SIMD lanes (lanes/attractor_lanes.hpp).
// The point runner (sweeps/point_pool.hpp) hands out one point at a time, in index order,
// while the lanes want many runs in flight: so the points are cut into groups of B T
// consecutive points (T threads, B points a block), and point i is computed with the others
// of its block {g + j, g + j + T, g + j + 2T, ...} (g the group's first point,
// j = (i - g) mod T) by the first thread that asks for one of them; the others are then
// looked up. Consecutive points fall into different blocks, so the T threads compute T
// blocks side by side, and the records (the checkpoint) still advance group by group. Every
// point is computed from its own inputs only, so the records do not depend on the blocks.

#include <algorithm>
#include <cstddef>
#include <functional>
#include <mutex>
#include <optional>
#include <vector>

namespace wheelset::sweeps {

// Points per block for `count` points on `threads` threads: enough groups (4) that the
// records, and so the checkpoint, advance in steps, within [least, most] points (least:
// enough runs to fill the lanes; most: the blocks still balance the threads).
inline std::size_t lane_block_points(std::size_t count, int threads, std::size_t least, std::size_t most) {
  const std::size_t t = static_cast<std::size_t>(std::max(threads, 1));
  return std::clamp<std::size_t>(count / (4 * t), least, most);
}

template <class Record>
class LaneBlocks {
 public:
  // The records of the points `index` (ascending) into records[k]; std::nullopt: stopped.
  using ComputeBlock =
      std::function<void(const std::vector<std::size_t>& index, std::vector<std::optional<Record>>& records)>;

  LaneBlocks(std::size_t total, int threads, std::size_t block_points, ComputeBlock compute)
      : records_(total), threads_(static_cast<std::size_t>(std::max(threads, 1))),
        block_points_(std::max<std::size_t>(block_points, 1)), group_(block_points_ * threads_),
        done_((total + group_ - 1) / group_ * threads_), compute_(std::move(compute)) {}

  // Point i's record, computing its block first if no thread has yet; thread-safe.
  std::optional<Record> point(std::size_t i) {
    const std::size_t first = i / group_ * group_, j = (i - first) % threads_;
    std::call_once(done_[first / group_ * threads_ + j], [&] { compute_block(first + j); });
    return records_[i];
  }

 private:
  void compute_block(std::size_t start) {
    std::vector<std::size_t> index;
    for (std::size_t k = 0, i = start; k < block_points_ && i < records_.size(); ++k, i += threads_)
      index.push_back(i);
    std::vector<std::optional<Record>> records(index.size());
    compute_(index, records);
    for (std::size_t k = 0; k < index.size(); ++k) records_[index[k]] = std::move(records[k]);
  }

  std::vector<std::optional<Record>> records_;
  std::size_t threads_, block_points_, group_;
  std::vector<std::once_flag> done_;
  ComputeBlock compute_;
};

}  // namespace wheelset::sweeps
