// Checkpoint and --resume of a bogie's wear run (docs/wear.md §5, docs/model.md §29.14): a run
// stopped after two wear steps (as an interrupt stops it, before a step) and resumed writes
// the uninterrupted run's files byte for byte; `wheelset wear --resume` continues such a
// directory; a fresh run into a directory with an unfinished run is refused (exit 2).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "wheelset/input/scenario_file.hpp"
#include "wheelset/study/vehicle_wear_run.hpp"
#include "command_output.hpp"
#include "vehicle_test_support.hpp"

using namespace wheelset;

namespace {

// The bogie of test_vehicle_wear.cpp's CLI test, 6 wear steps of 4 um; checkpoints after
// every step ("0 s"), so that the stop falls after one.
const std::string scenario_text =
    "[model]\nvehicle = \"bogie\"\n[parameters]\ne_L = \"0.4 mm\"\ne_R = \"0.3 mm\"\nbeta = \"45 deg\"\n"
    "[wheelset2]\ne_R = \"0.3 mm\"\nsigma_L = \"90 deg\"\n[run]\nspeed = \"25 m/s\"\n[initial]\ny = \"1 mm\"\n"
    "[wear]\ndistance = \"4000 km\"\nmax_depth_per_step = \"4 um\"\nn_rev = 1\nsettle_revolutions = 20\n"
    "resettle_revolutions = 5\ncheckpoint_interval = \"0 s\"\n";

std::string bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const char* const files[] = {"vehicle_wear_history.csv", "vehicle_profiles.csv", "vehicle_frictional_work.csv",
                             "summary.json"};

// A fresh directory `name` with the scenario file in it, and the two runs' directories.
struct Case {
  std::filesystem::path dir;
  std::string path, whole, parts;
  Scenario s;
  explicit Case(const std::string& name)
      : dir(test::fresh_directory(std::filesystem::temp_directory_path() / name)), path((dir / "bogie.toml").string()),
        whole((dir / "whole").string()), parts((dir / "parts").string()) {
    std::ofstream(path) << scenario_text;
    s = input::load_scenario(path);
  }
};

}  // namespace

TEST(VehicleWearResume, StoppedAndResumedRunWritesTheUninterruptedFiles) {
  const Case k("wheelset_test_vehicle_wear_resume");
  const auto& [dir, path, whole, parts, s] = k;
  const study::VehicleWearRun a = study::run_vehicle_wear_into(whole, s, scenario_text);
  ASSERT_FALSE(a.interrupted);
  ASSERT_GE(a.state.step, 4) << "the run must outlast the stop";
  int asked = 0;
  const study::VehicleWearRun b = study::run_vehicle_wear_into(parts, s, scenario_text, [&] { return ++asked <= 2; });
  ASSERT_TRUE(b.interrupted);
  EXPECT_EQ(b.state.step, 2);
  EXPECT_NE(bytes(dir / "parts" / "summary.json"), bytes(dir / "whole" / "summary.json"));  // "interrupted"
  // a fresh run would overwrite the unfinished one: refused
  EXPECT_THROW(study::check_fresh_vehicle_wear_directory(parts), ScenarioError);
  EXPECT_NO_THROW(study::check_fresh_vehicle_wear_directory(whole));
  ASSERT_TRUE(study::holds_vehicle_wear_checkpoint(parts));
  // resumed once more stopped after one step, then to the end
  Scenario r;
  asked = 0;
  EXPECT_TRUE(study::resume_vehicle_wear(parts, r, [&] { return ++asked <= 1; }).interrupted);
  EXPECT_EQ(r.source, s.source);
  const study::VehicleWearRun c = study::resume_vehicle_wear(parts, r);
  EXPECT_FALSE(c.interrupted);
  EXPECT_EQ(c.state.step, a.state.step);
  for (const char* f : files) EXPECT_EQ(bytes(dir / "parts" / f), bytes(dir / "whole" / f)) << f;
}

TEST(VehicleWearResume, CliResumesAStoppedBogieRun) {
  const Case k("wheelset_test_vehicle_wear_resume_cli");
  const auto& [dir, path, whole, parts, s] = k;
  const CommandResult w = run_wheelset("wear " + path + " --quiet --out " + whole);
  ASSERT_EQ(w.code, 0) << w.output;
  int asked = 0;
  ASSERT_TRUE(study::run_vehicle_wear_into(parts, s, scenario_text, [&] { return ++asked <= 3; }).interrupted);
  // a fresh run into the unfinished directory: one line naming it, exit 2
  const CommandResult refused = run_wheelset("wear " + path + " --quiet --out " + parts);
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_NE(refused.output.find(parts + ": holds an unfinished wear run"), std::string::npos) << refused.output;
  const CommandResult resumed = run_wheelset("wear --resume " + parts + " --quiet");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  for (const char* f : files) EXPECT_EQ(bytes(dir / "parts" / f), bytes(dir / "whole" / f)) << f;
}
