// Sweep scaling benchmark (docs/scaling.md). Measures, asserts nothing.
//
//   bench_sweep cost SPEEDS GPES [SETTLE_S WINDOW_S]
//       the cost of every point of a map of the example scenario (speed 20-240 m/s x GPE
//       0-1 mm at beta = 45 deg, one thread): the distribution of the per-point CPU time.
//   mpirun -n N bench_sweep dispatch POINTS [THREADS]
//       POINTS trivial points (a fixed map.csv record, no model run) through the whole
//       path of `wheelset map` under mpirun: the distributor, the record decoded on rank 0,
//       the checkpoint appended: rank 0's throughput when it only hands out and writes
//       (the other ranks compute). Without mpirun: the threads alone.
#include <algorithm>
#include <atomic>
#include <ctime>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

#include <mpi.h>

#include "mpi_distributor.hpp"
#include "stability_cli.hpp"
#include "wheelset/config/attractor_runs.hpp"
#include "wheelset/input/scenario_file.hpp"
#include "wheelset/study/sweep_run.hpp"

using namespace wheelset;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// CPU time of the calling thread [s]: on a shared machine the wall time of a point also
// counts the other processes' share of the cores.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::vector<double> range(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(n == 1 ? a : a + (b - a) * i / (n - 1));
  return v;
}

int cost(int n_speed, int n_gpe, double settle, double window) {
  const Scenario s = input::load_scenario(WHEELSET_SOURCE_DIR "/examples/stability_gpe_map.toml");
  sweeps::MapOptions mo;
  mo.speeds = range(20.0, 240.0, n_speed);
  mo.gpes = range(0.0, 1e-3, n_gpe);
  mo.beta = std::numbers::pi / 4.0;
  mo.attractor = attractor_options(s, settle, window);
  std::vector<double> t;
  std::printf("speed_m_s,gpe_m,class,cpu_s,wall_s\n");
  for (double v : mo.speeds)
    for (double g : mo.gpes) {
      const auto t0 = Clock::now();
      const double c0 = thread_cpu_seconds();
      const sweeps::MapPoint q = sweeps::classify_point(s.parameters, v, g, mo);
      t.push_back(thread_cpu_seconds() - c0);
      std::printf("%g,%g,%s,%.6f,%.6f\n", v, g, to_string(q.map_class), t.back(), seconds_since(t0));
    }
  std::vector<double> sorted = t;
  std::sort(sorted.begin(), sorted.end());
  auto pct = [&](double p) { return sorted[static_cast<std::size_t>(p * static_cast<double>(sorted.size() - 1))]; };
  const double total = std::accumulate(t.begin(), t.end(), 0.0);
  std::fprintf(stderr, "CPU time per point: points %zu  total %.2f s  mean %.1f ms  min %.1f  p10 %.1f  p50 %.1f  p90 %.1f  p99 %.1f  max %.1f ms"
                       "  (max/median %.1f)\n", t.size(), total, 1e3 * total / static_cast<double>(t.size()),
               1e3 * sorted.front(), 1e3 * pct(0.1), 1e3 * pct(0.5), 1e3 * pct(0.9), 1e3 * pct(0.99),
               1e3 * sorted.back(), sorted.back() / pct(0.5));
  return 0;
}

int dispatch(int argc, char** argv, std::size_t points, int threads) {
  auto mpi = mpi::start_if_launched(argc, argv);
  study::ThreadDistributor local;
  study::PointDistributor& where = mpi ? *mpi : static_cast<study::PointDistributor&>(local);
  sweeps::MapPoint q;
  q.speed = 123.456789012345;
  q.gpe = 3.3333333333333335e-4;
  q.beta = 0.7853981633974483;
  q.map_class = sweeps::MapClass::stable;
  q.from_rest.max_abs_y = 1.0159e-4, q.from_rest.max_YQ = 0.00927382681860484, q.from_rest.max_SumY = 1002.1107651330224;
  q.from_hunting_state = q.from_rest;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "wheelset_bench_sweep";
  std::unique_ptr<results::SweepCheckpoint> checkpoint;
  if (where.writes()) {
    std::filesystem::create_directories(dir);
    checkpoint = std::make_unique<results::SweepCheckpoint>(results::SweepCheckpoint::start(dir.string(), {"map", 1}));
  }
  study::SweepRunner<sweeps::MapPoint> runner(where, threads, nullptr, checkpoint.get(), false);
  if (mpi && where.processes() > 1) runner.set_writer_threads(0);  // rank 0 only hands out and writes
  if (mpi) MPI_Barrier(MPI_COMM_WORLD);                               // every rank up before the clock starts
  std::vector<std::optional<sweeps::MapPoint>> records;
  std::atomic<long long> here{0};
  const auto t0 = Clock::now();
  runner.run(points, [&](std::size_t) -> std::optional<sweeps::MapPoint> {
    ++here;
    return q;
  }, records, {});
  const double wall = seconds_since(t0);
  // the points computed on rank 0 itself; the rest came over MPI
  long long remote = 0, mine = here.load();
  if (mpi) MPI_Reduce(&mine, &remote, 1, MPI_LONG_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
  remote -= mine;
  if (where.writes())
    std::printf("ranks %d  threads/rank %d  points %zu  wall %.3f s  rank 0 takes in %.0f points/s (%.1f us each); "
                "%lld over MPI: %.0f points/s\n", where.processes(), threads, points, wall,
                static_cast<double>(points) / wall, 1e6 * wall / static_cast<double>(points), std::max(0LL, remote),
                static_cast<double>(std::max(0LL, remote)) / wall);
  if (where.writes()) std::filesystem::remove_all(dir);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "cost" && argc >= 4)
    return cost(std::atoi(argv[2]), std::atoi(argv[3]), argc > 4 ? std::atof(argv[4]) : 3.0,
                argc > 5 ? std::atof(argv[5]) : 2.0);
  if (mode == "dispatch" && argc >= 3)
    return dispatch(argc, argv, std::strtoull(argv[2], nullptr, 10), argc > 3 ? std::atoi(argv[3]) : 1);
  std::fprintf(stderr, "usage: bench_sweep cost SPEEDS GPES [SETTLE_S WINDOW_S] | [mpirun -n N] bench_sweep dispatch POINTS [THREADS]\n");
  return 2;
}
