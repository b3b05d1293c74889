// The contact calculator of one patch (analysis/creep_curve.hpp), its sweep text
// (input/creep_sweep_text.hpp) and its result files (creep.json, creep_curve.csv). The
// forces themselves are checked law by law (test_*.cpp of the contact laws) and against the
// independent reference (tests/reference/compare_creep.py).
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>
#include <unistd.h>

#include "wheelset/analysis/creep_curve.hpp"
#include "wheelset/input/creep_sweep_text.hpp"
#include "wheelset/results/creep_curve_csv.hpp"
#include "wheelset/results/creep_json.hpp"

namespace wheelset {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const char* name) {
  const fs::path d = fs::temp_directory_path() / ("wheelset_test_creep_" + std::string(name) + "_" +
                                                  std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(CreepCurve, SweepsOneCreepageAndHoldsTheOthersEndsIncluded) {
  CreepPatchSpec spec;
  spec.law = CreepLaw::shen_hedrick_elkins;
  const CreepPatch patch = make_creep_patch(spec);
  const CreepPoint base = creep_point(patch, 1e-4, -2e-4, 0.3);
  const auto curve = creep_curve(patch, base, {Creepage::xi_y, -0.01, 0.007, 18});
  ASSERT_EQ(curve.size(), 18u);
  EXPECT_EQ(curve.front().xi_y, -0.01);
  EXPECT_EQ(curve.back().xi_y, 0.007);  // exactly the end, not from + (to - from) rounded
  for (const CreepPoint& p : curve) {
    EXPECT_EQ(p.xi_x, 1e-4);
    EXPECT_EQ(p.phi, 0.3);
    const CreepPoint q = creep_point(patch, p.xi_x, p.xi_y, p.phi);  // each point is the law's own
    EXPECT_EQ(p.Fy, q.Fy);
    EXPECT_DOUBLE_EQ(p.Fy_over_muN, p.Fy / (spec.mu * spec.N));
  }
  // saturating law: |F| <= mu N (docs/model.md §13.3), reached at the large end
  EXPECT_LE(std::hypot(curve.front().Fx, curve.front().Fy), spec.mu * spec.N * (1 + 1e-12));
  EXPECT_GT(std::hypot(curve.front().Fx, curve.front().Fy), 0.999 * spec.mu * spec.N);
  EXPECT_THROW(creep_curve(patch, base, {Creepage::xi_x, 0, 1, 1}), std::invalid_argument);
}

TEST(CreepCurve, PatchSpecIsChecked) {
  CreepPatchSpec spec;
  spec.a = -1e-3;
  EXPECT_THROW(make_creep_patch(spec), std::invalid_argument);
  spec = CreepPatchSpec{};
  spec.speed = 0.0;
  EXPECT_THROW(make_creep_patch(spec), std::invalid_argument);
  spec = CreepPatchSpec{};
  spec.law = CreepLaw::kalker_linear;
  spec.nu = 0.7;  // outside Kalker's table (docs/model.md §13.1)
  EXPECT_THROW(make_creep_patch(spec), std::invalid_argument);
}

TEST(CreepSweepText, ParsesAndRefuses) {
  const CreepSweep s = input::parse_creep_sweep("phi=-2:3.5:7", "--sweep");
  EXPECT_EQ(s.swept, Creepage::phi);
  EXPECT_EQ(s.from, -2.0);
  EXPECT_EQ(s.to, 3.5);
  EXPECT_EQ(s.n, 7);
  for (const char* bad : {"xi_z=0:1:3", "xi_y0:1:3", "xi_y=0:1", "xi_y=0:1:1", "xi_y=0:1:3x", "xi_y=0:1:200000",
                          "xi_y=a:1:3", "xi_y=0:1:"}) {
    try {
      input::parse_creep_sweep(bad, "--sweep");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--sweep: ", 0), 0u) << e.what();
    }
  }
}

TEST(CreepResults, JsonAndCurveRoundTrip) {
  const fs::path dir = fresh_dir("roundtrip");
  CreepPatchSpec spec;
  spec.law = CreepLaw::polach;
  spec.polach_set = PolachSet::wet;
  spec.a = 8e-3, spec.b = 4e-3, spec.N = 82e3, spec.mu = 0.3, spec.nu = 0.25, spec.speed = 12.0;
  const CreepPatch patch = make_creep_patch(spec);
  const CreepPoint point = creep_point(patch, 2e-3, -1e-3, 0.5);
  const CreepSweep sweep{Creepage::xi_x, -0.02, 0.02, 9};
  const auto curve = creep_curve(patch, point, sweep);
  results::write_creep_curve_csv((dir / "creep_curve.csv").string(), sweep.swept, curve);
  results::write_creep_json((dir / "creep.json").string(), patch, point, sweep);

  const results::CreepJson j = results::read_creep_json((dir / "creep.json").string());
  EXPECT_EQ(j.law, CreepLaw::polach);
  EXPECT_EQ(j.point.Fx, point.Fx);  // shortest round-trip numbers: exact
  EXPECT_EQ(j.point.Fy, point.Fy);
  EXPECT_EQ(j.point.phi, 0.5);
  EXPECT_EQ(j.a, 8e-3);
  EXPECT_EQ(j.speed, 12.0);
  ASSERT_TRUE(j.kalker.has_value());
  EXPECT_EQ(j.kalker->C22, patch.constants.kalker.C22);
  ASSERT_TRUE(j.sweep.has_value());
  EXPECT_EQ(j.sweep->swept, Creepage::xi_x);
  EXPECT_EQ(j.sweep->n, 9);

  Creepage swept = Creepage::phi;
  const auto back = results::read_creep_curve_csv((dir / "creep_curve.csv").string(), &swept);
  EXPECT_EQ(swept, Creepage::xi_x);
  ASSERT_EQ(back.size(), curve.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].xi_x, curve[i].xi_x);
    EXPECT_EQ(back[i].Fx, curve[i].Fx);
    EXPECT_EQ(back[i].Fy, curve[i].Fy);
    EXPECT_EQ(back[i].Mz, curve[i].Mz);
  }
  fs::remove_all(dir);
}

TEST(CreepResults, ReaderNamesWhatIsWrong) {
  const fs::path dir = fresh_dir("bad");
  const fs::path p = dir / "creep.json";
  {
    std::FILE* f = std::fopen(p.string().c_str(), "w");
    std::fputs("{\"Fx\": 1, \"xi_x\": 0, \"xi_y\": 0, \"phi\": 0, \"settings\": {\"creep_law\": \"magic\"}}\n", f);
    std::fclose(f);
  }
  try {
    results::read_creep_json(p.string());
    ADD_FAILURE() << "accepted an unknown law";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("creep_law"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wheelset
