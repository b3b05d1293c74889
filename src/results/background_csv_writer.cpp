#include "wheelset/results/background_csv_writer.hpp"

#include <algorithm>
#include <utility>

namespace wheelset::io {

namespace {
// 8 blocks of 256 rows: the thread is woken once per 256 rows, and the calling thread waits
// only when it is 2048 rows ahead (400 kB of rows of 24 doubles).
constexpr std::size_t block_rows = 256;
constexpr std::size_t ring_blocks = 8;
}  // namespace

BackgroundCsvWriter::BackgroundCsvWriter(const std::string& path, std::vector<std::string> columns,
                                         const std::vector<std::string>& comments)
    : file_(path, std::move(columns), comments),
      columns_(file_.column_count()),
      ring_(ring_blocks * block_rows * columns_),
      block_size_(ring_blocks, 0),
      thread_([this] { format_blocks(); }) {}

BackgroundCsvWriter::~BackgroundCsvWriter() {
  if (!thread_.joinable()) return;
  {
    const std::lock_guard lock(mutex_);
    abandon_ = true;
  }
  work_.notify_one();
  thread_.join();
}

double* BackgroundCsvWriter::block(std::size_t counter) noexcept {
  return ring_.data() + (counter % ring_blocks) * block_rows * columns_;
}

void BackgroundCsvWriter::write_numbers(std::span<const double> values) {
  file_.check_fields(values.size());  // reads only the column names, which stay unchanged
  std::copy(values.begin(), values.end(), block(filling_) + fill_rows_ * columns_);
  ++rows_;
  if (++fill_rows_ == block_rows) publish_block();
}

void BackgroundCsvWriter::publish_block() {
  std::unique_lock lock(mutex_);
  block_size_[filling_ % ring_blocks] = fill_rows_;
  published_ = ++filling_;
  fill_rows_ = 0;
  work_.notify_one();
  space_.wait(lock, [this] { return filling_ - formatted_ < ring_blocks || failure_; });
  if (failure_) std::rethrow_exception(failure_);
}

void BackgroundCsvWriter::format_blocks() {
  std::unique_lock lock(mutex_);
  for (;;) {
    work_.wait(lock, [this] { return published_ > formatted_ || closing_ || abandon_; });
    if (abandon_ || published_ == formatted_) return;  // abandoned, or closing with every block written
    const double* rows = block(formatted_);
    const std::size_t n = block_size_[formatted_ % ring_blocks];
    lock.unlock();
    try {
      for (std::size_t r = 0; r < n; ++r) file_.write_numbers(std::span<const double>(rows + r * columns_, columns_));
    } catch (...) {
      lock.lock();
      failure_ = std::current_exception();
      space_.notify_one();
      return;
    }
    lock.lock();
    ++formatted_;
    space_.notify_one();
  }
}

void BackgroundCsvWriter::commit() {
  {
    const std::lock_guard lock(mutex_);
    if (fill_rows_ > 0) {
      block_size_[filling_ % ring_blocks] = fill_rows_;
      published_ = ++filling_;
      fill_rows_ = 0;
    }
    closing_ = true;
  }
  work_.notify_one();
  thread_.join();
  if (failure_) std::rethrow_exception(failure_);
  file_.commit();
}

}  // namespace wheelset::io
