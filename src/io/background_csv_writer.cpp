#include "wheelset/io/background_csv_writer.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace wheelset::io {

BackgroundCsvWriter::BackgroundCsvWriter(const std::string& path, std::vector<std::string> columns,
                                         const std::vector<std::string>& comments)
    : file_(path, std::move(columns), comments),
      columns_(file_.column_count()),
      record_width_(columns_),
      stride_(columns_),
      ring_(ring_blocks * block_rows * stride_),
      block_size_(ring_blocks, 0),
      thread_([this] { format_blocks(); }) {}

BackgroundCsvWriter::BackgroundCsvWriter(const std::string& path, std::vector<std::string> columns,
                                         RowTransform transform, std::size_t record_width)
    : file_(path, std::move(columns)),
      columns_(file_.column_count()),
      transform_(std::move(transform)),
      record_width_(record_width),
      stride_(std::max(columns_, record_width)),
      row_(columns_),
      ring_(ring_blocks * block_rows * stride_),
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
  if (transform_) throw std::logic_error("BackgroundCsvWriter: write_numbers with a RowTransform");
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
      // after a rejected row the blocks are only handed back, so that the caller goes on
      if (!rejected_) rejected_ = !format_rows(rows, n);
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

bool BackgroundCsvWriter::format_rows(const double* rows, std::size_t n) {
  for (std::size_t r = 0; r < n; ++r) {
    const std::span<const double> record(rows + r * stride_, record_width_);
    if (!transform_) {
      file_.write_numbers(record);
      continue;
    }
    if (!transform_(record, row_)) return false;
    file_.write_numbers(row_);
  }
  return true;
}

bool BackgroundCsvWriter::commit() {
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
  if (rejected_) return false;
  file_.commit();
  return true;
}

}  // namespace wheelset::io
