// The sweeps' records, checkpoint and runner (study/sweep_run.hpp, docs/scaling.md): a
// record reads back to the same bits; a checkpoint keeps whole lines only and refuses
// another sweep; a resumed batch computes only its missing points and ends with the records
// of an uninterrupted one. The points here are synthetic (no model run): what is checked is
// the bookkeeping, which does not depend on what a point costs.
#include <atomic>
#include <bit>
#include <csignal>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include "wheelset/config/scenario.hpp"
#include "wheelset/study/sweep_run.hpp"

namespace fs = std::filesystem;
using namespace wheelset;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("wheelset_test_sweep_run_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A point whose numbers exercise the number format: thirds, tiny and huge values, -0.
sweeps::MapPoint synthetic_point(std::size_t i) {
  sweeps::MapPoint q;
  q.speed = 10.0 + static_cast<double>(i) / 3.0;
  q.gpe = 1e-3 * std::sqrt(static_cast<double>(i));
  q.beta = i % 2 ? -0.0 : std::numbers::pi / 7.0;
  q.map_class = i % 3 ? sweeps::MapClass::stable : sweeps::MapClass::hunting;
  q.from_rest.max_abs_y = std::numeric_limits<double>::denorm_min() * static_cast<double>(i + 1);
  q.from_rest.max_SumY = 1e300 / static_cast<double>(i + 1);
  q.from_hunting_state.max_YQ = std::nextafter(0.8, 1.0);
  q.flag_YQ = i % 2 == 0;
  q.admissible = i % 5 == 0;
  return q;
}

bool same_bits(const sweeps::MapPoint& a, const sweeps::MapPoint& b) {
  auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  return bits(a.speed) == bits(b.speed) && bits(a.gpe) == bits(b.gpe) && bits(a.beta) == bits(b.beta) &&
         a.map_class == b.map_class && bits(a.from_rest.max_abs_y) == bits(b.from_rest.max_abs_y) && bits(a.from_rest.max_SumY) == bits(b.from_rest.max_SumY) &&
         bits(a.from_hunting_state.max_YQ) == bits(b.from_hunting_state.max_YQ) && a.flag_YQ == b.flag_YQ && a.admissible == b.admissible;
}

const results::SweepIdentity identity{"map", 0x1234abcdULL};

// One batch of n synthetic points on `threads` threads; compute fails (as a stopped point
// does) from point `stop_at` on; counts the points computed.
std::vector<std::optional<sweeps::MapPoint>> run_batch(results::SweepCheckpoint* checkpoint, std::size_t n, std::size_t stop_at,
                                               int threads, std::atomic<int>& computed) {
  study::ThreadDistributor threads_here;
  study::SweepRunner<sweeps::MapPoint> runner(threads_here, threads, nullptr, checkpoint, false);
  std::vector<std::optional<sweeps::MapPoint>> records;
  runner.run(n, [&](std::size_t i) -> std::optional<sweeps::MapPoint> {
    if (i >= stop_at) return std::nullopt;
    ++computed;
    return synthetic_point(i);
  }, records, {});
  return records;
}

}  // namespace

TEST(SweepRecord, ReadsBackToTheSameBits) {
  std::string lines;
  for (std::size_t i = 0; i < 12; ++i) lines += results::map_point_record(synthetic_point(i)) + "\n";
  const std::vector<sweeps::MapPoint> back = results::parse_map_point_records(lines, "test");
  ASSERT_EQ(back.size(), 12u);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_TRUE(same_bits(back[i], synthetic_point(i))) << i;
}

TEST(SweepRunner, ResumeComputesOnlyTheMissingPointsAndEndsAsAnUninterruptedRun) {
  const fs::path whole = scratch("whole"), cut = scratch("cut");
  std::atomic<int> computed{0};
  auto reference_checkpoint = results::SweepCheckpoint::start(whole.string(), identity);
  const auto reference = run_batch(&reference_checkpoint, 20, 20, 3, computed);
  EXPECT_EQ(computed.load(), 20);
  {
    // one thread, stopped at point 7: points 0..6 are finished and checkpointed
    auto first = results::SweepCheckpoint::start(cut.string(), identity);
    computed = 0;
    const auto partial = run_batch(&first, 20, 7, 1, computed);
    EXPECT_EQ(computed.load(), 7);
    EXPECT_FALSE(partial[7].has_value());
  }
  auto again = results::SweepCheckpoint::resume(cut.string(), identity);
  computed = 0;
  const auto resumed = run_batch(&again, 20, 20, 2, computed);
  EXPECT_EQ(computed.load(), 13);
  for (std::size_t i = 0; i < 20; ++i) {
    ASSERT_TRUE(resumed[i].has_value()) << i;
    EXPECT_TRUE(same_bits(*resumed[i], *reference[i])) << i;
  }
}

TEST(SweepCheckpoint, KeepsWholeLinesWithTheirChecksumOnly) {
  const fs::path d = scratch("torn");
  {
    auto c = results::SweepCheckpoint::start(d.string(), identity);
    for (std::size_t i = 0; i < 4; ++i) c.append(0, i, results::map_point_record(synthetic_point(i)));
  }
  const fs::path points = d / "checkpoint" / "points.part";
  std::string text;
  {
    std::ifstream in(points, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  // the third line with one digit of its record changed: it and everything after are cut
  const std::size_t third = text.find('\n', text.find('\n') + 1) + 1;
  std::string corrupt = text;
  corrupt[corrupt.find(',', third) - 1] ^= 1;
  std::ofstream(points, std::ios::binary | std::ios::trunc) << corrupt;
  EXPECT_EQ(results::SweepCheckpoint::resume(d.string(), identity).records(0).size(), 2u);
  // a torn last line (a kill within the write) is cut; the whole lines before it stay
  std::ofstream(points, std::ios::binary | std::ios::trunc) << text.substr(0, text.size() - 5);
  auto c = results::SweepCheckpoint::resume(d.string(), identity);
  EXPECT_EQ(c.records(0).size(), 3u);
  EXPECT_EQ(c.records(1).size(), 0u);
  EXPECT_EQ(fs::file_size(points), text.find('\n', third) + 1);
}

TEST(SweepCheckpoint, RefusesAnotherSweepAndChangesNothing) {
  const fs::path d = scratch("other");
  {
    auto c = results::SweepCheckpoint::start(d.string(), identity);
    c.append(0, 0, results::map_point_record(synthetic_point(0)));
  }
  const auto size = fs::file_size(d / "checkpoint" / "points.part");
  EXPECT_THROW(results::SweepCheckpoint::resume(d.string(), {"map", identity.hash + 1}), ScenarioError);
  EXPECT_THROW(results::SweepCheckpoint::resume(d.string(), {"tolerance", identity.hash}), ScenarioError);
  EXPECT_THROW(results::SweepCheckpoint::resume(scratch("none").string(), identity), ScenarioError);
  EXPECT_EQ(fs::file_size(d / "checkpoint" / "points.part"), size);
  EXPECT_EQ(results::SweepCheckpoint::resume(d.string(), identity).records(0).size(), 1u);
}

TEST(SweepCheckpoint, AFailedAppendIsReportedAtTheEndAndKeepsTheWholeLines) {
  const fs::path d = scratch("full");
  auto c = results::SweepCheckpoint::start(d.string(), identity);
  // a file size limit stands in for a full disk: write(2) fails with EFBIG (SIGXFSZ ignored)
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  const std::string record = results::map_point_record(synthetic_point(1));
  rlimit small = old;
  small.rlim_cur = 3 * (record.size() + 30);
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  for (std::size_t i = 0; i < 10; ++i) c.append(0, i, record);
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous);
  EXPECT_THROW(c.finish(), std::runtime_error);
  // what was written is whole lines and a torn one at most: resume keeps the whole ones
  const auto kept = results::SweepCheckpoint::resume(d.string(), identity).records(0);
  EXPECT_GE(kept.size(), 2u);
  EXPECT_LT(kept.size(), 10u);
  for (const auto& [i, text] : kept) EXPECT_EQ(text, record) << i;
}
