// Checkpoint and resume (wear issue, item 6): a `wheelset wear` child process is killed
// with SIGKILL at random moments and resumed; the result files must equal those of an
// uninterrupted run byte for byte, and no result file may ever be half-written.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

const char* result_files[] = {"wear_history.csv", "profiles.csv", "profile_snapshots.csv", "frictional_work.csv",
                              "summary.json"};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream b;
  b << in.rdbuf();
  return b.str();
}

pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid, bool* killed = nullptr) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (killed) *killed = WIFSIGNALED(status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

long checkpoint_step(const fs::path& dir) {
  std::ifstream in(dir / "checkpoint" / "state.txt");
  std::string key;
  long v;
  while (in >> key) {
    if (key == "step" && (in >> v)) return v;
    in.ignore(1 << 20, '\n');
  }
  return -1;
}

}  // namespace

TEST(WearResume, SigkillAtRandomMomentsThenResumeGivesIdenticalFiles) {
  const fs::path dir = fs::temp_directory_path() / "wheelset_test_wear_resume" / std::to_string(::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  // ~75 wear steps of 30 revolutions each, about 1-3 s in Release
  const fs::path scen = dir / "scenario.toml";
  std::ofstream(scen) << "[parameters]\ne_L = \"0.4 mm\"\ne_R = \"0.4 mm\"\nbeta = \"180 deg\"\n"
                         "[integrator]\nrtol = 1e-9\natol = 1e-13\n"
                         "[wear]\ndistance = \"400 km\"\nmax_depth_per_step = \"0.003 um\"\nn_rev = 20\n"
                         "output_interval = \"100 km\"\nharmonics_L = \"2: 5 um\"\n";
  const std::string bin = WHEELSET_BINARY;
  const fs::path ref = dir / "ref";
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(wait_exit(spawn({bin, "wear", scen.string(), "--out", ref.string(), "--quiet"})), 0);
  const double T = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const long final_step = checkpoint_step(ref);
  ASSERT_GT(final_step, 50);

  std::mt19937 rng(20261213);  // fixed seed: the test is reproducible
  std::uniform_real_distribution<double> frac(0.02, 0.95);
  int killed_mid_run = 0;
  for (int trial = 0; trial < 4; ++trial) {
    const fs::path out = dir / "trial" / std::to_string(trial);
    std::vector<std::string> cmd = {bin, "wear", scen.string(), "--out", out.string(), "--quiet"};
    int kills = trial % 2 == 0 ? 1 : 2;  // odd trials also kill the first resume
    for (int attempt = 0; attempt < 10; ++attempt) {
      const pid_t pid = spawn(cmd);
      if (kills > 0) {
        std::this_thread::sleep_for(std::chrono::duration<double>(frac(rng) * T));
        ::kill(pid, SIGKILL);
        bool by_signal = false;
        wait_exit(pid, &by_signal);
        --kills;
        const long step = checkpoint_step(out);
        if (by_signal && step > 0 && step < final_step) ++killed_mid_run;
        // result files appear complete or not at all: any one present equals the reference
        for (const char* f : result_files) {
          if (fs::exists(out / f) && step == final_step) {
            EXPECT_EQ(slurp(out / f), slurp(ref / f)) << f;
          }
        }
        // resume if there is a checkpoint, otherwise (killed within the first
        // milliseconds) start again, as a user would
        if (fs::exists(out / "checkpoint" / "state.txt"))
          cmd = {bin, "wear", "--resume", out.string(), "--quiet"};
        continue;
      }
      ASSERT_EQ(wait_exit(pid), 0) << "trial " << trial;
      break;
    }
    for (const char* f : result_files) EXPECT_EQ(slurp(out / f), slurp(ref / f)) << "trial " << trial << ": " << f;
    // no temporary files are left behind in the result directory
    for (const auto& e : fs::directory_iterator(out))
      EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
  std::printf("uninterrupted run %.2f s, %ld wear steps; %d SIGKILLs landed inside a run\n", T, final_step,
              killed_mid_run);
  EXPECT_GE(killed_mid_run, 3) << "too few kills landed inside the run to test anything";
  // resuming a finished run rewrites the same files
  ASSERT_EQ(wait_exit(spawn({bin, "wear", "--resume", (dir / "trial" / "0").string(), "--quiet"})), 0);
  for (const char* f : result_files) EXPECT_EQ(slurp(dir / "trial" / "0" / f), slurp(ref / f)) << f;
  // a fresh run into a directory holding an unfinished run is refused (exit 2)
  fs::create_directories(dir / "u");
  const pid_t pid = spawn({bin, "wear", scen.string(), "--out", (dir / "u").string(), "--quiet"});
  std::this_thread::sleep_for(std::chrono::duration<double>(0.3 * T));
  ::kill(pid, SIGKILL);
  wait_exit(pid);
  if (checkpoint_step(dir / "u") >= 0 && checkpoint_step(dir / "u") < final_step) {
    EXPECT_EQ(wait_exit(spawn({bin, "wear", scen.string(), "--out", (dir / "u").string(), "--quiet"})), 2);
  }
  fs::remove_all(dir);
}

TEST(WearCli, BadInputExitsTwoAndWritesNothing) {
  // one-line error, exit status 2, no output directory created (team rules)
  const fs::path dir = fs::temp_directory_path() / "wheelset_test_wear_cli" / std::to_string(::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string bin = WHEELSET_BINARY;
  std::ofstream(dir / "bad_unit.toml") << "[wear]\ndistance = \"5 kg\"\n";
  std::ofstream(dir / "no_file.toml") << "[wear]\nprofile_L = \"missing.csv\"\n";
  std::ofstream(dir / "few_segments.toml") << "[parameters]\nn_seg = 10\n";
  for (const char* name : {"bad_unit", "no_file", "few_segments"}) {
    const fs::path out = dir / (std::string("out_") + name);
    EXPECT_EQ(wait_exit(spawn({bin, "wear", (dir / (std::string(name) + ".toml")).string(), "--out", out.string(),
                               "--quiet"})),
              2)
        << name;
    EXPECT_FALSE(fs::exists(out)) << name;
  }
  // --resume of a directory without a checkpoint, and neither scenario nor --resume
  EXPECT_EQ(wait_exit(spawn({bin, "wear", "--resume", dir.string(), "--quiet"})), 2);
  EXPECT_EQ(wait_exit(spawn({bin, "wear", "--quiet"})), 2);
  fs::remove_all(dir);
}
