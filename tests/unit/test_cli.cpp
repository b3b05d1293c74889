// The `wheelset run` front end, driven as a user would: exit codes, messages, files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <csignal>
#include <sys/wait.h>
#include <unistd.h>

#include "run_scenarios.hpp"
#include "command_output.hpp"
#include "wheelset_test_paths.hpp"

namespace fs = std::filesystem;

namespace {

using Result = CommandResult;
Result run(const std::string& args) { return run_wheelset(args); }

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("wheelset_cli_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path write(const fs::path& dir, const std::string& text) {
  const fs::path f = dir / "scenario.toml";
  std::ofstream(f) << text;
  return f;
}

std::string read(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool empty_dir(const fs::path& d) { return !fs::exists(d) || fs::is_empty(d); }

}  // namespace

TEST(Cli, HelpDocumentsTheOptions) {
  const Result top = run("--help");
  EXPECT_EQ(top.code, 0);
  EXPECT_NE(top.output.find("run"), std::string::npos);
  const Result r = run("run --help");
  EXPECT_EQ(r.code, 0);
  for (const char* opt : {"--out", "--quiet", "--no-progress", "scenario"})
    EXPECT_NE(r.output.find(opt), std::string::npos) << opt;
  const Result v = run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.output.find("wheelset"), std::string::npos);
}

TEST(Cli, DefaultRunWritesTheDocumentedFiles) {
  const fs::path d = scratch("default");
  const Result r = run("run --out " + (d / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string csv = read(d / "out" / "timeseries.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.rfind("t,x,y,psi,xdot,ydot,psidot,N_L,N_R,Fx_L,Fx_R,Fy_L,Fy_R,F_flange,YQ_L,YQ_R,SumY,P_L,P_R,yddot", 0), 0u)
      << header;
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  const std::string json = read(d / "out" / "summary.json");
  for (const char* key : {"\"max_abs_y\"", "\"flange_contact_fraction\"", "\"max_YQ\"", "\"max_SumY\"",
                          "\"wheel_lift\"", "\"derailed\"", "\"steps\"", "\"wall_time_s\"", "\"parameters\"",
                          "\"m_w\"", "\"n_seg\"", "\"speed\"", "\"input\"", "\"initial\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  // no temporary files left behind
  for (const auto& e : fs::directory_iterator(d / "out"))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(Cli, DerailmentIsAReportedResult) {
  const fs::path d = scratch("derail");
  const fs::path f = write(d, wheelset::run_scenarios::derailment);
  const Result r = run("run " + f.string() + " --out " + (d / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string json = read(d / "out" / "summary.json");
  EXPECT_NE(json.find("\"derailed\": true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"status\": \"derailed\""), std::string::npos);
  const std::string csv = read(d / "out" / "timeseries.csv");
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_EQ(csv.find("inf"), std::string::npos);
}

struct BadCase {
  const char* name;
  const char* toml;
  const char* expected;  // must appear in the message
};

class CliBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliBadInput, ExitsNonZeroNamesTheProblemAndWritesNothing) {
  const BadCase& c = GetParam();
  const fs::path d = scratch(c.name);
  const fs::path f = write(d, c.toml);
  const fs::path out = d / "out";
  const Result r = run("run " + f.string() + " --out " + out.string());
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("scenario.toml"), std::string::npos) << r.output;
  // exactly one line of message
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_TRUE(empty_dir(out)) << "output written despite the error";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadInput,
    ::testing::Values(BadCase{"unknown_key", "[parameters]\nmass = 3\n", "parameters.mass"},
                      BadCase{"wrong_type", "[run]\nspeed = true\n", "run.speed"},
                      BadCase{"negative_mass", "[parameters]\nm_w = \"-511 kg\"\n", "parameters.m_w"},
                      BadCase{"zero_speed", "[run]\nspeed = 0\n", "run.speed"},
                      BadCase{"nan", "[parameters]\nk0 = nan\n", "parameters.k0"},
                      BadCase{"malformed", "[run\nspeed = 3\n", "malformed TOML"},
                      BadCase{"wrong_unit", "[parameters]\ndelta = \"9.1 kg\"\n", "parameters.delta"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Cli, MissingScenarioFileIsNamed) {
  const fs::path d = scratch("missing");
  const Result r = run("run " + (d / "nope.toml").string() + " --out " + (d / "out").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("nope.toml"), std::string::npos) << r.output;
  EXPECT_TRUE(empty_dir(d / "out"));
}

TEST(Cli, UnwritableOutputIsReported) {
  const fs::path d = scratch("unwritable");
  std::ofstream(d / "file") << "x";
  const Result r = run("run --out " + (d / "file" / "sub").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("file"), std::string::npos) << r.output;
}

TEST(Cli, NumericalBlowUpIsAReportedResultWithoutNaN) {
  const fs::path d = scratch("blowup");
  const fs::path f = write(d, wheelset::run_scenarios::euler_blow_up);
  const Result r = run("run " + f.string() + " --out " + (d / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string json = read(d / "out" / "summary.json");
  EXPECT_NE(json.find("\"status\": \"blow_up\""), std::string::npos) << json;
  const std::string csv = read(d / "out" / "timeseries.csv");
  for (const char* bad : {"nan", "inf", "NaN", "Inf"}) EXPECT_EQ(csv.find(bad), std::string::npos) << bad;
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 1);
}

TEST(Cli, SigintStopsCleanlyAndKeepsCompleteRows) {
  const fs::path d = scratch("sigint");
  const fs::path f = write(d, "[run]\nduration = \"100000 s\"\n[initial]\ny = \"1 mm\"\n");
  const fs::path out = d / "out";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string o = out.string(), s = f.string();
    std::freopen("/dev/null", "w", stdout);
    execl(WHEELSET_BINARY, WHEELSET_BINARY, "run", s.c_str(), "--out", o.c_str(), "--quiet", (char*)nullptr);
    _exit(127);
  }
  ::usleep(700 * 1000);
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string json = read(out / "summary.json");
  EXPECT_NE(json.find("\"status\": \"interrupted\""), std::string::npos);
  const std::string csv = read(out / "timeseries.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.back(), '\n');
  // every row complete: as many commas as the header
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const auto commas = std::count(line.begin(), line.end(), ',');
  long rows = 0;
  while (std::getline(in, line)) {
    ASSERT_EQ(std::count(line.begin(), line.end(), ','), commas) << "row " << rows;
    ++rows;
  }
  EXPECT_GT(rows, 10);
  for (const auto& e : fs::directory_iterator(out)) EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos);
}

TEST(Cli, PlotFlagOnAnalysisCommandsWritesFigures) {
  // --plot exists on every command that writes results (docs/figures.md); a small map is
  // the cheapest of them. Needs gnuplot, which scripts/install-deps.sh installs.
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    // in CI a missing gnuplot is a broken environment, not a reason to pass
    if (std::getenv("CI") != nullptr) FAIL() << "gnuplot not installed and CI is set";
    GTEST_SKIP() << "gnuplot not installed";
  }
  const fs::path d = scratch("plotflag");
  const Result r = run("map " + std::string(WHEELSET_SOURCE_DIR) +
                       "/examples/stability_gpe_map.toml --speeds 20:240:2 --gpe 0:1e-3:2 --no-progress --quiet --plot --out " +
                       (d / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(d / "out" / "map.csv"));
  EXPECT_TRUE(fs::exists(d / "out" / "figures" / "stability_map.png"));
  EXPECT_TRUE(fs::exists(d / "out" / "figures" / "stability_map.svg"));
}

// `wheelset tolerance` (docs/stability.md §5a): a search and a Monte Carlo run write their
// documented files; each bad option is one line with exit 2 and nothing written.
TEST(Cli, ToleranceWritesTheDocumentedFiles) {
  const fs::path d = scratch("tolerance");
  const std::string scenario = std::string(WHEELSET_SOURCE_DIR) + "/examples/stability_gpe_map.toml";
  const std::string runs = " --settle 0.5s --window 0.5s --no-progress --quiet -j 2";
  Result r = run("tolerance " + scenario + " --speeds 120:150:2 --beta-points 3 --refine 1 --gpe-max 3mm" + runs +
                 " --out " + (d / "search").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string csv = read(d / "search" / "tolerance.csv");
  EXPECT_EQ(csv.rfind("speed,any_admissible,e_tol,worst_beta,worst_case,next_gpe,limited_by,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3) << csv;
  EXPECT_TRUE(fs::exists(d / "search" / "tolerance_phases.csv"));
  EXPECT_NE(read(d / "search" / "summary.json").find("\"e_tol\""), std::string::npos);
  r = run("tolerance " + scenario + " --speeds 120:150:2 --monte-carlo 6 --e-tol 1mm" + runs + " --out " +
          (d / "mc").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string samples = read(d / "mc" / "mc_samples.csv");
  EXPECT_EQ(std::count(samples.begin(), samples.end(), '\n'), 13) << samples;
  EXPECT_NE(read(d / "mc" / "mc_probability.csv").find("wilson_lo"), std::string::npos);
}

// The attractor runs of `map` use dopri5 with the scenario's tolerances: an [integrator] key
// is named as ignored only when its value is not what the runs use.
TEST(Cli, MapNamesOnlyTheIntegratorKeysItOverrides) {
  const fs::path d = scratch("map_ignored_keys");
  const std::string runs = " --speeds 50:60:2 --gpe \"0 mm:0.2 mm:2\" --settle 0.2s --window 0.2s --no-progress --quiet";
  const auto scenario = [&](const std::string& integrator) {
    return write(d, "[integrator]\n" + integrator + "rtol = 1e-8\n").string();
  };
  Result r = run("map " + scenario("method = \"dopri5\"\nadaptive = true\nlocate_events = true\n") + runs +
                 " --out " + (d / "same").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("ignoring [integrator]"), std::string::npos) << r.output;
  r = run("map " + scenario("method = \"rk4\"\ndt = \"1 ms\"\n") + runs + " --out " + (d / "other").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("ignoring [integrator] dt, [integrator] method (the runs use dopri5"), std::string::npos)
      << r.output;
}

TEST(Cli, ToleranceBadOptionsAreOneLineAndWriteNothing) {
  const std::string scenario = std::string(WHEELSET_SOURCE_DIR) + "/examples/stability_gpe_map.toml";
  struct Case { const char* name; const char* options; const char* expected; };
  for (const Case c : {Case{"e_tol_zero", "--monte-carlo 10 --e-tol 0", "--e-tol"},
                       Case{"no_tol", "--monte-carlo 10", "--e-tol"},
                       Case{"samples_zero", "--monte-carlo 0 --e-tol 1mm", "--monte-carlo"},
                       Case{"beta_grid", "--beta-points 1", "--beta-points"},
                       Case{"rayleigh_no_sigma", "--monte-carlo 5 --distribution rayleigh", "--sigma"},
                       Case{"distribution", "--monte-carlo 5 --distribution normal --e-tol 1mm", "normal"},
                       Case{"gpe_max_angle", "--gpe-max \"3 deg\"", "--gpe-max"},
                       Case{"resolution", "--gpe-max 1mm --gpe-resolution 2mm", "--gpe-resolution"}}) {
    const fs::path d = scratch(std::string("tolerance_bad_") + c.name);
    const Result r = run("tolerance " + scenario + " --speeds 100:150:2 " + c.options + " --out " + (d / "out").string());
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.name << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << c.name << ": " << r.output;
    EXPECT_TRUE(empty_dir(d / "out")) << c.name;
  }
}

// `wheelset life` (docs/model.md §19): the map is one wear run per point, the same as
// `wheelset wear` of that point on the life map's loop (docs/wear.md §8), and close to it on
// the [wear] defaults' (--exact); it does not depend on the thread count; the distance to an
// OOR limit goes with 1/e^2.
TEST(Cli, LifeMapIsTheWearRunOfEachPointAndIndependentOfThreads) {
  const fs::path d = scratch("life");
  const std::string example = std::string(WHEELSET_SOURCE_DIR) + "/examples/life_egg_small.toml";
  const std::string grid = " --gpe \"0.2 mm:0.4 mm:2\" --beta \"0 deg:180 deg:2\" --no-progress --quiet";
  Result r = run("life " + example + grid + " -j 1 --out " + (d / "j1").string());
  ASSERT_EQ(r.code, 0) << r.output;
  r = run("life " + example + grid + " -j 2 --out " + (d / "j2").string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"life.csv", "summary.json"}) EXPECT_EQ(read(d / "j1" / f), read(d / "j2" / f)) << f;

  // rows gpe-major: (0.2 mm, 0), (0.2 mm, 180 deg), (0.4 mm, 0), (0.4 mm, 180 deg)
  std::istringstream csv(read(d / "j1" / "life.csv"));
  std::string line;
  std::getline(csv, line);
  ASSERT_EQ(line, "speed,gpe,beta,end,status,reached,distance_km,wear_steps,oor_pp");
  std::vector<double> km;
  while (std::getline(csv, line)) {
    std::vector<std::string> cell;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cell.push_back(c);
    ASSERT_EQ(cell.size(), 9u) << line;
    EXPECT_EQ(cell[3], "reprofiling_limit_oor") << line;
    km.push_back(std::stod(cell[6]));
  }
  ASSERT_EQ(km.size(), 4u);
  // the frictional power goes with the square of the forced creepage, which is linear in e
  // (docs/wear.md §7), so the OOR grows with e^2 and the distance to a limit with 1/e^2:
  // a ratio of 4; measured 4.03 (the wear feedback adds a little), allowed 4 +- 5 %
  EXPECT_NEAR(km[2 * 0 + 1] / km[2 * 1 + 1], 4.0, 0.2);
  EXPECT_NEAR(km[0] / km[2], 4.0, 0.2);

  // the example sets no loop key, so the map runs the life map's own loop (docs/wear.md §8)
  const std::string summary_j1 = read(d / "j1" / "summary.json");
  EXPECT_NE(summary_j1.find("\"newton_resettle\": true"), std::string::npos) << summary_j1;
  EXPECT_NE(summary_j1.find("\"n_rev\": 1,"), std::string::npos) << summary_j1;

  // --exact runs the [wear] defaults (resettle 10 + n_rev 5): the same ends, the distances
  // measured within 1.2e-6 relative of the life map's (docs/wear.md §8); the bound 1e-5 is
  // 1/300 of the march's own error at a 1 um step (0.3 %, docs/wear.md §8)
  r = run("life " + example + grid + " -j 2 --exact --out " + (d / "exact").string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::istringstream exact_csv(read(d / "exact" / "life.csv"));
  std::getline(exact_csv, line);
  for (std::size_t i = 0; std::getline(exact_csv, line); ++i) {
    std::vector<std::string> cell;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cell.push_back(c);
    ASSERT_EQ(cell.size(), 9u) << line;
    ASSERT_LT(i, km.size());
    EXPECT_EQ(cell[3], "reprofiling_limit_oor") << line;
    EXPECT_NE(std::stod(cell[6]), km[i]) << line;  // another loop: not the same run
    EXPECT_NEAR(std::stod(cell[6]) / km[i], 1.0, 1e-5) << line;
  }
  EXPECT_NE(read(d / "exact" / "summary.json").find("\"n_rev\": 5,"), std::string::npos);

  // the point (0.4 mm, 180 deg) is `wheelset wear` of the example with those GPEs and the
  // life map's loop
  std::string text = read(example);
  text += "\nn_rev = 1\nnewton_resettle = true\n";  // [wear] is the example's last table
  text.insert(text.find("[run]"), "[parameters]\ne_L = \"0.4 mm\"\ne_R = \"0.4 mm\"\nbeta = \"180 deg\"\n\n");
  const fs::path wear_scenario = write(d, text);
  r = run("wear " + wear_scenario.string() + " --quiet --no-progress --out " + (d / "wear").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string summary = read(d / "wear" / "summary.json");
  const std::size_t at = summary.find("\"limit_distance_km\":");
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(std::stod(summary.substr(at + 20)), km[3]);

  // an angle without its unit is bad input: one line naming the option, nothing written
  r = run("life " + example + " --gpe \"0.2 mm:0.4 mm:2\" --beta 0:180:2 --out " + (d / "bad").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--beta"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_TRUE(empty_dir(d / "bad"));
}
