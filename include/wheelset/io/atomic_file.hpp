#pragma once
// A result file that appears complete or not at all: written to a temporary file in the
// same directory, flushed and fsync'ed, then renamed over the target by commit().
// Destroying an uncommitted AtomicFile removes the temporary file.

#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

namespace wheelset::io {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // throws std::runtime_error if it cannot create
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* handle() noexcept { return f_; }
  void write(std::string_view text);
  void commit();  // throws std::runtime_error on a write/flush/rename failure
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
  // The stdio buffer of this file alone: one per open file, since several may be open at
  // once; not thread_local, whose local-exec model cannot link into the Python module.
  std::unique_ptr<char[]> buffer_;
  bool committed_ = false;
};

// Writes a whole file atomically.
void write_file_atomically(const std::string& path, std::string_view text);

// Creates the directory (and parents) and checks that it is writable; throws
// std::runtime_error with a one-line reason.
void prepare_output_directory(const std::string& dir);

}  // namespace wheelset::io
