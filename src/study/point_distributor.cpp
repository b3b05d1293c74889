#include "wheelset/study/point_distributor.hpp"

#include <mutex>

#include "wheelset/sweeps/point_pool.hpp"

namespace wheelset::study {

std::size_t ThreadDistributor::run(const PointBatch& batch) {
  std::mutex writer;
  return sweeps::run_point_pool(batch.todo.size(), batch.threads, batch.stop, [&](std::size_t k) {
    std::optional<std::string> record = batch.compute(batch.todo[k]);
    if (!record) return false;
    std::lock_guard<std::mutex> lock(writer);
    batch.accept(batch.todo[k], std::move(*record));
    return true;
  });
}

}  // namespace wheelset::study
