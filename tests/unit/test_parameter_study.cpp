// The parameter study (sweeps/parameter_study.hpp): a value's record reads back to the
// same bits, nan and "none" included, so a value computed on another rank writes the same
// param_study.csv; the study does not depend on the thread count; each value's v_cr is the
// linear critical speed of its own parameter set (the lateral stiffness raises v_cr, docs/
// model.md §10: a stiffer primary suspension holds the wheelset's yaw harder).
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "wheelset/analysis/linear_stability.hpp"
#include "wheelset/sweeps/parameter_study.hpp"
#include "wheelset/results/parameter_study_csv.hpp"
#include "wheelset/study/sweep_run.hpp"

using namespace wheelset;

namespace {

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

void expect_same_bits(const sweeps::ParameterStudyPoint& a, const sweeps::ParameterStudyPoint& b) {
  EXPECT_EQ(bits(a.value), bits(b.value));
  EXPECT_EQ(bits(a.v_cr), bits(b.v_cr));
  EXPECT_EQ(bits(a.hunting_frequency_hz), bits(b.hunting_frequency_hz));
  EXPECT_EQ(bits(a.v_lim_continuation), bits(b.v_lim_continuation));
  EXPECT_EQ(a.criticality, b.criticality);
  EXPECT_EQ(bits(a.v_lim_ramp), bits(b.v_lim_ramp));
}

std::vector<Parameters> with_s_y(const std::vector<double>& values) {
  std::vector<Parameters> ps(values.size(), Parameters{});
  for (std::size_t i = 0; i < values.size(); ++i) set_parameter(ps[i], "s_y", values[i]);
  return ps;
}

}  // namespace

TEST(ParameterStudyRecord, ReadsBackToTheSameBits) {
  sweeps::ParameterStudyPoint found;
  found.value = 1.0 / 3.0;
  found.v_cr = std::nextafter(127.0, 200.0);
  found.hunting_frequency_hz = std::numeric_limits<double>::denorm_min();
  found.v_lim_continuation = 126.5;
  found.criticality = HopfCriticality::subcritical;
  found.v_lim_ramp = -0.0;
  const sweeps::ParameterStudyPoint none;  // nothing found: nan and "none"
  const std::string lines = results::parameter_study_record(found) + "\n" + results::parameter_study_record(none);
  const auto back = results::parse_parameter_study_records(lines, "test");
  ASSERT_EQ(back.size(), 2u);
  expect_same_bits(back[0], found);
  EXPECT_EQ(bits(back[1].value), bits(none.value));
  EXPECT_TRUE(std::isnan(back[1].v_cr) && std::isnan(back[1].v_lim_ramp));
  EXPECT_EQ(back[1].criticality, HopfCriticality::not_computed);
}

TEST(ParameterStudy, DoesNotDependOnTheThreadsAndGivesEachValuesOwnCriticalSpeed) {
  const std::vector<double> values = {2e5, 1e6, 3e6};
  const auto ps = with_s_y(values);
  sweeps::ParameterStudyOptions o;
  o.vcr_min = 1.0, o.vcr_max = 1000.0, o.tol = 1e-3;
  o.threads = 1;
  const auto one = sweeps::parameter_study(ps, values, o);
  o.threads = 3;
  study::ThreadDistributor threads;
  study::SweepRunner<sweeps::ParameterStudyPoint> runner(threads, o.threads, nullptr, nullptr, false);
  const auto three = sweeps::parameter_study(ps, values, o, {}, &runner);  // through the records, as under MPI
  ASSERT_EQ(one.size(), values.size());
  ASSERT_EQ(three.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    ASSERT_TRUE(one[i] && three[i]);
    expect_same_bits(*one[i], *three[i]);
    const LinearCriticalSpeed lin = linear_critical_speed(ps[i], o.vcr_min, o.vcr_max, 400, o.tol);
    ASSERT_TRUE(lin.found);
    EXPECT_EQ(bits(one[i]->v_cr), bits(lin.v_cr));
    if (i > 0) {
      EXPECT_GT(one[i]->v_cr, one[i - 1]->v_cr);  // stiffer: faster
    }
  }
}

TEST(ParameterStudy, AStoppedStudyKeepsNoRecord) {
  const std::vector<double> values = {2e5, 1e6};
  std::atomic<bool> stop{true};
  sweeps::ParameterStudyOptions o;
  o.stop = &stop;
  const auto r = sweeps::parameter_study(with_s_y(values), values, o);
  ASSERT_EQ(r.size(), values.size());
  EXPECT_FALSE(r[0] || r[1]);
}
