#include "wheelset/results/background_csv_writer.hpp"

#include <algorithm>
#include <utility>

namespace wheelset::io {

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

void BackgroundCsvWriter::write_numbers(std::span<const double> values) {
  file_.check_fields(values.size());  // reads only the column names, which stay unchanged
  append_row([values](std::span<double> row) { std::copy(values.begin(), values.end(), row.begin()); });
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
