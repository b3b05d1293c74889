// SIGINT/SIGTERM on the long commands (map, bifurcation, stability, paper, wear): each stops
// cleanly, keeps what it had finished (complete rows, atomic files), says in summary.json
// (study.json for paper) that it was interrupted and where, and exits 130. The signal is
// sent once the child has reported progress (a --log-progress line, a stage line or a wear
// checkpoint), never after a sleep, so the tests do not depend on the machine's speed.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include "wheelset_test_paths.hpp"

namespace fs = std::filesystem;

namespace {

const std::string examples = std::string(WHEELSET_SOURCE_DIR) + "/examples/";

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("wheelset_interrupt_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json read_json(const fs::path& f) { return nlohmann::json::parse(slurp(f)); }

// A `wheelset` child with stdout on /dev/null and stderr on a pipe read line by line.
class Child {
 public:
  explicit Child(const std::vector<std::string>& args) {
    int fd[2];
    if (::pipe(fd) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(fd[1], STDERR_FILENO);
      ::close(fd[0]);
      ::close(fd[1]);
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, STDOUT_FILENO);
      std::vector<char*> argv{const_cast<char*>(WHEELSET_BINARY)};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(WHEELSET_BINARY, argv.data());
      ::_exit(127);
    }
    ::close(fd[1]);
    err_ = ::fdopen(fd[0], "r");
  }
  ~Child() {
    if (err_ != nullptr) std::fclose(err_);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  // Reads stderr until a line contains `fragment`; false if stderr ends first.
  bool wait_for_line(const std::string& fragment) {
    char buf[4096];
    while (std::fgets(buf, sizeof buf, err_) != nullptr) {
      stderr_ += buf;
      if (std::string(buf).find(fragment) != std::string::npos) return true;
    }
    return false;
  }
  void signal(int sig) const { ::kill(pid_, sig); }
  // Reads the rest of stderr and returns the exit code (128 + signal if killed).
  int finish() {
    char buf[4096];
    while (std::fgets(buf, sizeof buf, err_) != nullptr) stderr_ += buf;
    int status = 0;
    ::waitpid(pid_, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  pid_t pid() const { return pid_; }
  const std::string& stderr_text() const { return stderr_; }

 private:
  pid_t pid_ = -1;
  FILE* err_ = nullptr;
  std::string stderr_;
};

// Data rows of a CSV file, each checked to have as many fields as the header.
long complete_rows(const fs::path& csv) {
  std::istringstream in(slurp(csv));
  std::string line;
  if (!std::getline(in, line)) return -1;
  const auto commas = std::count(line.begin(), line.end(), ',');
  long rows = 0;
  while (std::getline(in, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), commas) << csv << " row " << rows;
    ++rows;
  }
  return rows;
}

void expect_no_temporary_files(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

}  // namespace

TEST(CliInterrupt, MapKeepsTheFinishedPoints) {
  const fs::path out = scratch("map") / "out";
  // 200 points: far more than can finish between the first progress line and the signal
  Child c({"map", examples + "stability_gpe_map.toml", "--speeds", "20:240:20", "--gpe", "0 mm:1 mm:10", "--beta",
           "45 deg", "-j", "2", "--settle", "1 s", "--window", "1 s", "--log-progress", "--out", out.string()});
  ASSERT_TRUE(c.wait_for_line("map: 1/200 points")) << c.stderr_text();
  c.signal(SIGINT);
  ASSERT_EQ(c.finish(), 130) << c.stderr_text();
  const auto j = read_json(out / "summary.json");
  EXPECT_EQ(j.at("status"), "interrupted");
  const long done = j.at("interrupted").at("points_done").get<long>();
  EXPECT_GE(done, 1);
  EXPECT_LT(done, 200);
  EXPECT_EQ(complete_rows(out / "map.csv"), done);
  // gpe_limit.csv holds only the speeds whose every GPE was finished
  EXPECT_LE(complete_rows(out / "gpe_limit.csv") * 10, done);
  expect_no_temporary_files(out);
}

TEST(CliInterrupt, BifurcationStopsOnSigtermAndKeepsTheFinishedSpeeds) {
  const fs::path out = scratch("bifurcation") / "out";
  Child c({"bifurcation", examples + "stability_soft_suspension.toml", "--speeds", "30:70:0.5", "--settle", "1 s",
           "--window", "1 s", "--log-progress", "--out", out.string()});
  ASSERT_TRUE(c.wait_for_line("bifurcation: 1/")) << c.stderr_text();
  c.signal(SIGTERM);
  ASSERT_EQ(c.finish(), 130) << c.stderr_text();
  const auto j = read_json(out / "summary.json");
  EXPECT_EQ(j.at("status"), "interrupted");
  const long done = j.at("interrupted").at("speeds_done").get<long>();
  EXPECT_GE(done, 1);
  EXPECT_LT(done, j.at("interrupted").at("speeds_total").get<long>());
  EXPECT_EQ(complete_rows(out / "bifurcation.csv"), done);
  EXPECT_FALSE(fs::exists(out / "branch.csv"));  // the continuation never ran
  expect_no_temporary_files(out);
}

TEST(CliInterrupt, StabilityNonlinearParameterStudyKeepsTheFinishedValues) {
  const fs::path out = scratch("stability") / "out";
  // each value runs a continuation and a ramp-down, which the signal cuts short
  Child c({"stability", examples + "stability_soft_suspension.toml", "--speeds", "5:100:5", "--nonlinear", "--param",
           "s_y=0.1 MN/m:0.3 MN/m:40", "--log-progress", "--out", out.string()});
  ASSERT_TRUE(c.wait_for_line("stability: 1/40 values")) << c.stderr_text();
  c.signal(SIGINT);
  ASSERT_EQ(c.finish(), 130) << c.stderr_text();
  const auto j = read_json(out / "summary.json");
  EXPECT_EQ(j.at("status"), "interrupted");
  EXPECT_EQ(j.at("interrupted").at("stage"), "parameter study");
  const long done = j.at("interrupted").at("param_values_done").get<long>();
  EXPECT_GE(done, 1);
  EXPECT_LT(done, 40);
  EXPECT_EQ(complete_rows(out / "param_study.csv"), done);
  EXPECT_GT(complete_rows(out / "eigen.csv"), 0);
  EXPECT_TRUE(fs::exists(out / "branch.csv"));  // the base case's nonlinear stage was finished
  expect_no_temporary_files(out);
}

TEST(CliInterrupt, PaperKeepsTheFinishedStages) {
  const fs::path out = scratch("paper") / "out";
  Child c({"paper", "--quick", "-j", "2", "--no-progress", "--out", out.string()});
  ASSERT_TRUE(c.wait_for_line("paper [2/")) << c.stderr_text();  // stage 2 of any count
  c.signal(SIGINT);
  ASSERT_EQ(c.finish(), 130) << c.stderr_text();
  const auto j = read_json(out / "study.json");
  EXPECT_EQ(j.at("status"), "interrupted");
  const int stages_done = j.at("interrupted").at("stages_done").get<int>();
  EXPECT_GE(stages_done, 1);
  EXPECT_LT(stages_done, 9);
  EXPECT_GT(complete_rows(out / "stability" / "eigen.csv"), 0);
  EXPECT_FALSE(fs::exists(out / "report.html"));
  expect_no_temporary_files(out);
}

TEST(CliInterrupt, WearKeepsTheFinishedStepsAndResumesToTheSameFiles) {
  const fs::path d = scratch("wear");
  const fs::path scen = d / "scenario.toml";
  std::ofstream(scen) << "[parameters]\ne_L = \"0.4 mm\"\ne_R = \"0.4 mm\"\nbeta = \"180 deg\"\n"
                         "[wear]\ndistance = \"400 km\"\nmax_depth_per_step = \"0.003 um\"\nn_rev = 20\n"
                         "output_interval = \"100 km\"\nharmonics_L = \"2: 5 um\"\ncheckpoint_interval = \"0 s\"\n";
  const fs::path ref = d / "ref", out = d / "out";
  {
    Child r({"wear", scen.string(), "--quiet", "--out", ref.string()});
    ASSERT_EQ(r.finish(), 0) << r.stderr_text();
  }
  Child c({"wear", scen.string(), "--quiet", "--out", out.string()});
  // the checkpoint's step count tells how far the child is (it checkpoints every step)
  for (;;) {
    std::ifstream in(out / "checkpoint" / "state.txt");
    std::string key;
    long step = -1;
    while (in >> key)
      if (key == "step" && (in >> step)) break;
    if (step >= 3) break;
    int status = 0;
    ASSERT_NE(::waitpid(c.pid(), &status, WNOHANG), c.pid()) << "the run ended before wear step 3";
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  c.signal(SIGINT);
  ASSERT_EQ(c.finish(), 130) << c.stderr_text();
  EXPECT_NE(c.stderr_text().find("--resume"), std::string::npos) << c.stderr_text();
  const auto j = read_json(out / "summary.json");
  EXPECT_EQ(j.at("status"), "interrupted");
  const long done = j.at("interrupted").at("wear_steps_done").get<long>();
  EXPECT_GE(done, 3);
  EXPECT_EQ(complete_rows(out / "wear_history.csv"), done);
  expect_no_temporary_files(out);
  Child resumed({"wear", "--resume", out.string(), "--quiet"});
  ASSERT_EQ(resumed.finish(), 0) << resumed.stderr_text();
  for (const char* f : {"wear_history.csv", "profiles.csv", "profile_snapshots.csv", "frictional_work.csv", "summary.json"})
    EXPECT_EQ(slurp(out / f), slurp(ref / f)) << f;
}
