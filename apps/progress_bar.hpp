#pragma once
// A one-line progress bar on stderr, shown only on a terminal and only once a job has
// taken longer than a second (short runs stay quiet).

#include <chrono>
#include <string>

namespace wheelset::app {

class ProgressBar {
 public:
  ProgressBar(std::string label, bool enabled);
  ~ProgressBar();
  // fraction in [0, 1]; `detail` is appended (e.g. "t = 1.2 s"). Cheap to call often.
  void update(double fraction, const std::string& detail = {});
  void finish();

 private:
  std::string label_;
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

bool stderr_is_terminal();

}  // namespace wheelset::app
