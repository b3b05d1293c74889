// Cost of a contact table (docs/model.md §26): S1002 on UIC60 1:40 over +-12 mm by 0.05 mm
// (481 grid rows and the located jumps), the default of `wheelset geometry`; target < 0.5 s.
// Also one rigid contact solve and the EN 15302 conicity curve of the table.
#include <benchmark/benchmark.h>

#include "wheelset/geometry/builtin_profiles.hpp"
#include "wheelset/geometry/conicity.hpp"
#include "wheelset/geometry/contact_table.hpp"

namespace wg = wheelset::geometry;

namespace {

const wg::ContactGeometry& geometry() {
  static const wg::ContactGeometry g({wg::s1002(), wg::s1002(), wg::uic60()}, wg::TrackLayout{});
  return g;
}

void BM_ContactTable(benchmark::State& state) {
  for (auto _ : state) {
    const wg::ContactGeometry g({wg::s1002(), wg::s1002(), wg::uic60()}, wg::TrackLayout{});
    benchmark::DoNotOptimize(g.table(wg::TableSettings{}));
  }
}
BENCHMARK(BM_ContactTable)->Unit(benchmark::kMillisecond);

void BM_ContactSolve(benchmark::State& state) {
  double y = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(geometry().solve(y));
    y = y > 0.01 ? 0 : y + 1e-4;
  }
}
BENCHMARK(BM_ContactSolve)->Unit(benchmark::kMicrosecond);

void BM_ConicityCurve(benchmark::State& state) {
  const wg::DeltaR d = wg::delta_r_of(geometry().table(wg::TableSettings{}));
  for (auto _ : state) benchmark::DoNotOptimize(wg::conicity_curve(d, wg::standard_amplitudes()));
}
BENCHMARK(BM_ConicityCurve)->Unit(benchmark::kMillisecond);

}  // namespace
