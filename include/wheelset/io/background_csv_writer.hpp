#pragma once
// A CSV file of number rows formatted and written on a thread of its own, so that the
// formatting (std::to_chars, most of the cost of a run's fine output) overlaps the
// computation that produces the rows. write_numbers copies the row's doubles into a bounded
// ring of blocks of rows; the thread formats every full block through a CsvWriter and hands
// it back, so the file is byte for byte what a CsvWriter given the same rows writes, in the
// same order, whatever the timing. A write error on the thread is thrown by a later
// write_numbers or by commit; a writer destroyed without commit() leaves no file
// (AtomicFile), so a failed run never leaves half a file behind.
// With a RowTransform the ring holds records (what the rows are computed from) instead of
// rows, and the thread turns each into its row before formatting it: so the computation of
// the row moves off the calling thread too.

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "wheelset/io/csv.hpp"

namespace wheelset::io {

class BackgroundCsvWriter {
 public:
  // Fills row (one value per column) from record; false rejects the row: the thread then
  // formats no more rows and commit() commits no file. Called on the thread, in row order.
  using RowTransform = std::function<bool(std::span<const double> record, std::span<double> row)>;

  // Writes the comment lines and the header at once (on the calling thread: a file that
  // cannot be created throws here), then starts the thread.
  BackgroundCsvWriter(const std::string& path, std::vector<std::string> columns,
                      const std::vector<std::string>& comments = {});
  // Rows computed on the thread: append_row fills records of record_width values, which
  // transform turns into rows.
  BackgroundCsvWriter(const std::string& path, std::vector<std::string> columns, RowTransform transform,
                      std::size_t record_width);
  ~BackgroundCsvWriter();  // stops the thread; without commit() no file appears
  BackgroundCsvWriter(const BackgroundCsvWriter&) = delete;
  BackgroundCsvWriter& operator=(const BackgroundCsvWriter&) = delete;

  // Appends a row of numbers; throws std::invalid_argument if it has not one value per
  // column, and what the thread threw if it failed. Waits only while every block is full.
  void write_numbers(std::span<const double> values);
  // The same with the row filled in place by fill(std::span<double>) (one value per column;
  // with a RowTransform, one record of record_width values).
  template <class Fill>
  void append_row(Fill fill) {
    fill(std::span<double>(block(filling_) + fill_rows_ * stride_, record_width_));
    ++rows_;
    if (++fill_rows_ == block_rows) publish_block();
  }
  // Waits until the thread has written every row, then commits the file and returns true;
  // returns false, committing nothing, if the RowTransform rejected a row. Throws what the
  // thread or the commit threw.
  bool commit();
  long rows() const noexcept { return rows_; }

 private:
  // 8 blocks of 256 rows: the thread is woken once per 256 rows, and the calling thread
  // waits only when it is 2048 rows ahead (400 kB of rows of 24 doubles).
  static constexpr std::size_t block_rows = 256;
  static constexpr std::size_t ring_blocks = 8;
  // Hands the block being filled to the thread and waits for a free one.
  void publish_block();
  void format_blocks();  // the thread's loop
  // Formats the n rows (or records) from rows; false when the transform rejected one.
  bool format_rows(const double* rows, std::size_t n);
  double* block(std::size_t counter) noexcept {
    return ring_.data() + (counter % ring_blocks) * block_rows * stride_;
  }

  CsvWriter file_;  // only the thread touches it between the constructor and commit
  std::size_t columns_;
  RowTransform transform_;     // empty: the ring holds the rows themselves
  std::size_t record_width_;   // values per row or record in the ring
  std::size_t stride_;         // ring slots per row or record (the larger of the two widths)
  std::vector<double> row_;    // the thread's row computed from a record
  bool rejected_ = false;      // the thread's: the transform rejected a row
  std::vector<double> ring_;             // ring_blocks blocks of block_rows rows [the rows' units]
  std::vector<std::size_t> block_size_;  // rows in each published block
  // the calling thread's side
  std::size_t filling_ = 0;    // blocks published so far = the counter of the block being filled
  std::size_t fill_rows_ = 0;  // rows in the block being filled
  long rows_ = 0;
  // shared, under mutex_
  std::mutex mutex_;
  std::condition_variable work_, space_;
  std::size_t published_ = 0, formatted_ = 0;  // block counters
  bool closing_ = false;   // commit: write what is published, then end
  bool abandon_ = false;   // destroyed without commit: end now
  std::exception_ptr failure_;
  std::thread thread_;
};

}  // namespace wheelset::io
