// The variational equations' trial step (analysis/variational.hpp, 48 components: the
// shooting and continuation's flow maps, docs/stability.md §3) for 8 runs: 8 scalar
// DormandPrince54::try_step on VariationalSystem against one lanes' batch
// (lanes/variational_lanes.hpp) per Highway target, alternating, on hunting-cycle states of
// the paper's wheelset at 8 speeds. Prints CPU time per 8-run trial step and whether the
// lanes' stages are bitwise the scalar ones.
//   bench_variational_lanes [ROUNDS]      (default 5 rounds of 2000 trial steps each)
#include <bit>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "wheelset/analysis/variational.hpp"
#include "wheelset/integrate/dormand_prince.hpp"
#include "wheelset/lanes/variational_lanes.hpp"

namespace {

using namespace wheelset;

double cpu_now() { return double(std::clock()) / CLOCKS_PER_SEC; }

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 5;
  constexpr int steps = 2000;
  std::vector<Model> models;
  std::vector<VariationalState> z;
  for (int i = 0; i < lanes::max_lanes; ++i) {
    models.push_back(make_model(Parameters{}, 120.0 + 5.0 * i));
    State x;
    x << 0.0, 4e-3, 1e-3 * (i - 4), 0.0, 0.02 * (i - 3), -0.01 * i;  // on a cycle of a few mm
    z.push_back(VariationalSystem::initial(x));
  }
  const double h = 2e-4, t0 = 0.01;
  std::vector<VariationalSystem> sys;
  std::vector<integrate::DormandPrince54<VariationalState>> dp(models.size());
  for (std::size_t i = 0; i < models.size(); ++i) {
    sys.emplace_back(models[i], true);
    sys[i].set_region({-1, 1});
    dp[i].init(sys[i], z[i], t0);
  }
  VariationalState x1, err;
  lanes::LaneConstants consts{};
  lanes::VariationalLaneBatch batch{};
  batch.lanes = lanes::max_lanes;
  for (int i = 0; i < lanes::max_lanes; ++i) {
    lanes::set_lane_model(consts, i, models[i]);
    lanes::set_variational_lane_step(batch, i, z[i].data(), dp[i].derivative_begin().data(), t0, h,
                                     FlangeBranch::Free, models[i].p.delta);
  }
  std::printf("%-8s %14s %14s %8s %s\n", "target", "scalar us/step", "lanes us/step", "ratio", "bitwise");
  for (std::int64_t t = lanes::supported_targets(); t != 0; t &= t - 1) {
    const std::int64_t target = t & ~(t - 1);
    lanes::force_target(target);
    double scalar_s = 0.0, lanes_s = 0.0;
    for (int r = 0; r < rounds; ++r) {
      double c0 = cpu_now();
      for (int s = 0; s < steps; ++s)
        for (std::size_t i = 0; i < models.size(); ++i) dp[i].try_step(sys[i], z[i], t0, h, x1, err);
      scalar_s += cpu_now() - c0;
      c0 = cpu_now();
      for (int s = 0; s < steps; ++s) lanes::try_variational_steps(consts, batch);
      lanes_s += cpu_now() - c0;
    }
    bool same = true;
    for (std::size_t i = 0; i < models.size(); ++i) {
      dp[i].try_step(sys[i], z[i], t0, h, x1, err);
      for (int r = 0; r < lanes::n_variational_state; ++r)
        same = same && std::bit_cast<std::uint64_t>(x1[r]) == std::bit_cast<std::uint64_t>(batch.x1[r][i]);
    }
    const double n = double(rounds) * steps;
    std::printf("%-8s %14.2f %14.2f %8.2f %s\n", lanes::target_name(target), 1e6 * scalar_s / n, 1e6 * lanes_s / n,
                scalar_s / lanes_s, same ? "yes" : "NO");
  }
  lanes::force_target(0);
  return 0;
}
