// The bogie and the car on the track model (docs/model.md §29.16): a frame at rest gives each
// wheelset the single wheelset's track-model slopes to the bit; in the fixed-frame limit of
// §29.7 each wheelset's run is the single wheelset's track-model run; the trailing wheelset's
// vertical response is the leading one's a_i / v later on a level sinusoid (an independent
// check of the delay: the sinusoid knows nothing of the vehicle); mirror symmetry; the
// independent SciPy reference (tests/reference/vehicle_ref.py with its track model); and
// `wheelset run`, `stability` and `map` on a bogie with vertical = "track".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelset/model/vehicle/track_system.hpp"
#include "command_output.hpp"
#include "vehicle_reference.hpp"
#include "vehicle_test_support.hpp"
#include "wheelset_test_paths.hpp"

using namespace wheelset;

namespace {

Parameters on_track_model(Parameters p) {
  p.vertical.model = VerticalModel::Track;
  return p;
}

// A level and cross-level sinusoid of 20 m (§28.7): it moves the wheelsets vertically and
// in roll, and (with alignment) laterally.
IrregularitySettings sinusoid(double alignment) {
  IrregularitySettings o;
  o.spectrum = IrregularitySpectrum::sinusoid;
  o.amplitude = {alignment, 0.8e-3, 0.4e-3, 0.0};
  o.wavelength = 20.0;
  return o;
}

std::vector<double> sample_times(double t0, double t_end, int n) {
  std::vector<double> t;
  for (int k = 1; k <= n; ++k) t.push_back(t0 + (t_end - t0) * k / n);
  return t;
}

}  // namespace

TEST(VehicleTrack, FrameAtRestGivesEachWheelsetTheTrackModelsSlopes) {
  // each wheelset's 22 slopes are TrackWheelsetSystem's on its own Model (its GPE, its place
  // on the irregular track) to the bit: the frame at rest adds exactly 0
  Parameters p = on_track_model(test::gpe_wheelset());
  p.irregularity = sinusoid(1e-3);
  VehicleParameters vp;
  vp.vehicle = Vehicle::car;
  vp.other_wheelsets = {{{0.2e-3, 0.6e-3, 2.5, 1.3}, {0.0, 0.5e-3, 0.0, 0.0}, {1e-3, 1e-3, 3.0, 0.2}}};
  p.vehicle = vp;
  const VehicleModel vm = make_vehicle_model(p, 40.0);
  CarTrackSystem sys(vm);
  using L = CarTrackSystem::layout;
  CarTrackSystem::state_type x = CarTrackSystem::state_type::Zero(), dx;
  for (int i = 0; i < 4; ++i) {
    const int w = L::wheelset_offset(i);
    x[w + Y] = 1e-3 * (i + 1) * (i % 2 ? -1 : 1);
    x[w + PSI] = 2e-4 * (i + 1);
    x[w + XDOT] = 1e-3;
    x[w + vertical_position_offset + VZ] = 1e-5 * (i + 1);
    x[w + vertical_position_offset + VPHI] = -3e-6 * i;
    x[w + vertical_velocity_offset + VZR_L] = 1e-3;
  }
  for (double t : {0.0, 0.123, 1.7}) {
    sys(x, dx, t);
    for (int i = 0; i < 4; ++i) {
      TrackState ref;
      TrackWheelsetSystem single(vm.wheelset[std::size_t(i)]);
      single(CarTrackSystem::wheelset_state(x, i), ref, t);
      for (int c = 0; c < track_state_size; ++c)
        EXPECT_EQ(dx[L::wheelset_offset(i) + c], ref[c]) << "wheelset " << i << " component " << c << " t=" << t;
    }
  }
}

TEST(VehicleTrack, HeavyStiffFrameReproducesTheSingleWheelsetsTrackModelRuns) {
  // frames and body x F (§29.7): the frame moves as 1/F under the primary forces, ~2e-8 of the
  // wheelset's at F = 1e9, which bounds the lateral error; the vertical parts do not see the
  // frame (§29.16), so theirs is the integrators' (rtol 1e-12). GPE on both wheelsets and
  // the sinusoid, so that the loads, the rails and the lateral motion all move.
  Parameters p = on_track_model(test::gpe_wheelset());
  p.irregularity = sinusoid(1e-3);
  p = test::heavy_stiff_vehicle(p, Vehicle::bogie, 1e9);
  p.vehicle.other_wheelsets[0] = {0.2e-3, 0.6e-3, 2.5, 1.3};
  const VehicleModel vm = make_vehicle_model(p, 30.0);
  BogieTrackSystem sys(vm);
  using L = BogieTrackSystem::layout;
  BogieTrackSystem::state_type x0 = vehicle_track_state<2>(State::Zero());
  x0[L::wheelset_offset(0) + Y] = 2e-3;
  x0[L::wheelset_offset(1) + Y] = -1e-3;
  const std::vector<double> times = sample_times(0.0, 0.6, 120);
  const auto bogie = test::dense_samples(sys, x0, times);
  for (int i = 0; i < 2; ++i) {
    TrackWheelsetSystem single(vm.wheelset[std::size_t(i)]);
    const auto ref = test::dense_samples(single, TrackState(BogieTrackSystem::wheelset_state(x0, i)), times);
    TrackState scale = TrackState::Zero(), err = TrackState::Zero();
    for (std::size_t k = 0; k < times.size(); ++k) {
      scale = scale.cwiseMax(ref[k].cwiseAbs());
      err = err.cwiseMax((BogieTrackSystem::wheelset_state(bogie[k], i) - ref[k]).cwiseAbs());
    }
    for (int c : {int(Y), int(PSI), vertical_position_offset + VZ, vertical_position_offset + VPHI,
                  vertical_position_offset + VZR_L, vertical_position_offset + VZB_R}) {
      RecordProperty("error_w" + std::to_string(i) + "_c" + std::to_string(c), testing::PrintToString(err[c] / scale[c]));
      EXPECT_LT(err[c], 1e-6 * scale[c]) << "wheelset " << i << " component " << c;
    }
  }
}

TEST(VehicleTrack, TrailingWheelsetMeetsTheLevelSinusoid2abOverVLater) {
  // balanced wheelsets centred on a level and cross-level sinusoid (no alignment): the
  // vertical response is forced by the rails alone (§17.1: it does not see the lateral one),
  // so once the start's transient has died out the trailing wheelset's is the leading one's
  // delayed by 2 a_b / v (§29.12). The slowest vertical mode at §17.3's defaults is 30.6 Hz
  // with damping ratio 0.066 (`wheelset stability`'s vertical modes, §17.4): it decays at
  // 12.7 /s, by e^-17.8 before t = 1.4 s, where the comparison starts; it measured 2.6e-4 of
  // the largest value from t = 0.4 s, as e^-5.1 predicts. Tolerance 1e-6 of the largest value.
  Parameters p = on_track_model(Parameters{});
  p.irregularity = sinusoid(0.0);
  p = test::heavy_stiff_vehicle(p, Vehicle::bogie, 1e6);
  const double v = 30.0, delay = 2.0 * p.vehicle.bogie.a_b / v;
  const VehicleModel vm = make_vehicle_model(p, v);
  BogieTrackSystem sys(vm);
  using L = BogieTrackSystem::layout;
  const std::vector<double> times = sample_times(1.4, 1.6, 40);
  std::vector<double> all = times;
  for (double t : times) all.push_back(t + delay);
  std::sort(all.begin(), all.end());
  const auto run = test::dense_samples(sys, vehicle_track_state<2>(State::Zero()), all, test::tight_dopri5(1e-10, 1e-14));
  auto at = [&](double t) { return run[std::size_t(std::find(all.begin(), all.end(), t) - all.begin())]; };
  for (int q : {VZ, VPHI, VZR_L, VZS_R, VZB_L}) {
    const int c = vertical_position_offset + q;
    double scale = 0.0, err = 0.0;
    for (double t : times) {
      const double lead = at(t)[L::wheelset_offset(0) + c], trail = at(t + delay)[L::wheelset_offset(1) + c];
      scale = std::max(scale, std::abs(lead));
      err = std::max(err, std::abs(trail - lead));
    }
    RecordProperty("delay_error_q" + std::to_string(q), testing::PrintToString(err / scale));
    EXPECT_GT(scale, 0.0);
    EXPECT_LT(err, 1e-6 * scale) << "vertical coordinate " << q;
  }
}

TEST(VehicleTrack, MirroredBogieRunsTheMirroredTrajectory) {
  // y, psi, phi -> -y, -psi, -phi of every body, the wheelsets' roll -> -roll and the left
  // and the right track swapped, with each wheelset's GPE mirrored (as the rigid bogie's
  // test, tests/unit/test_vehicle_model.cpp; its tolerance 1e-9 of each component's largest
  // value for the wheel angle grid's round-off)
  Parameters pa = on_track_model(test::gpe_wheelset());
  pa.vehicle.vehicle = Vehicle::bogie;
  pa.vehicle.other_wheelsets[0] = {0.2e-3, 0.6e-3, 2.5, 1.3};
  Parameters pb = pa;
  pb.e_L = pa.e_R;
  pb.e_R = pa.e_L;
  pb.sigma_L = pa.sigma_L + pa.beta;
  pb.beta = -pa.beta;
  const WheelsetGpe g = pa.vehicle.other_wheelsets[0];
  pb.vehicle.other_wheelsets[0] = {g.e_R, g.e_L, -g.beta, g.sigma_L + g.beta};
  const VehicleModel ma = make_vehicle_model(pa, 45.0), mb = make_vehicle_model(pb, 45.0);
  BogieTrackSystem sa(ma), sb(mb);
  using L = BogieTrackSystem::layout;
  using Vec = BogieTrackSystem::state_type;
  Vec xa = vehicle_track_state<2>(State::Zero());
  xa[L::wheelset_offset(0) + Y] = 4e-3;
  xa[L::wheelset_offset(1) + PSI] = 1e-3;
  xa[L::frame_offset(0) + BY] = 1e-3;
  xa[L::frame_offset(0) + BPHIDOT] = 1e-3;
  // the mirror image: a sign per component and the left and the right track exchanged
  auto mirrored = [](const Vec& x) {
    Vec m = x;
    for (int i = 0; i < 2; ++i) {
      const int w = L::wheelset_offset(i);
      for (int c : {Y, PSI, YDOT, PSIDOT}) m[w + c] = -x[w + c];
      for (int off : {vertical_position_offset, vertical_velocity_offset}) {
        m[w + off + VPHI] = -x[w + off + VPHI];
        for (int k = 0; k < 3; ++k) std::swap(m[w + off + VZR_L + k], m[w + off + VZR_R + k]);
      }
    }
    for (int c = 0; c < 6; ++c) m[L::frame_offset(0) + c] = -x[L::frame_offset(0) + c];
    return m;
  };
  const std::vector<double> times = sample_times(0.0, 0.6, 60);
  const auto ta = test::dense_samples(sa, xa, times), tb = test::dense_samples(sb, mirrored(xa), times);
  Vec scale = Vec::Zero();
  for (const Vec& x : ta) scale = scale.cwiseMax(x.cwiseAbs());
  for (std::size_t k = 0; k < times.size(); ++k) {
    const Vec ma_k = mirrored(ta[k]);
    for (int c = 0; c < Vec::RowsAtCompileTime; ++c)
      EXPECT_NEAR(tb[k][c], ma_k[c], 1e-9 * scale[c]) << "t=" << times[k] << " c=" << c;
  }
}

TEST(VehicleTrackReference, BogieTrajectory) {
  // GPE on both wheelsets, damped frame, 0.3 s from a lateral start: every one of the 50
  // components against the reference's (both integrate to rtol 1e-12) to 1e-6 of its largest
  // value, the reference comparisons' tolerance (tests/reference/README.md)
  Parameters p = on_track_model(Parameters{});
  p.e_L = 0.8e-3;
  p.e_R = 0.3e-3;
  p.beta = 1.1;
  p.sigma_L = 0.4;
  VehicleParameters vp;
  vp.vehicle = Vehicle::bogie;
  vp.bogie.k_z = 3.0e3;
  vp.other_wheelsets[0] = {0.2e-3, 0.6e-3, 2.5, 1.3};
  p.vehicle = vp;
  const double v = 40.0;
  const VehicleModel vm = make_vehicle_model(p, v);
  BogieTrackSystem sys(vm);
  using L = BogieTrackSystem::layout;
  using Vec = BogieTrackSystem::state_type;
  Vec x0 = vehicle_track_state<2>(State::Zero());
  x0[L::wheelset_offset(0) + Y] = 3e-3;
  x0[L::wheelset_offset(1) + Y] = -1e-3;
  x0[L::frame_offset(0) + BY] = 1e-3;
  const std::vector<double> times = sample_times(0.0, 0.3, 30);
  const std::vector<Vec> ours = test::dense_samples(sys, x0, times);
  nlohmann::json in = test::reference_input(p, vp, v);
  in["vertical"] = test::vertical_reference_input(p);
  const double worst = test::compare_trajectory_with_reference(in, x0, times, ours);
  RecordProperty("worst_relative_error", testing::PrintToString(worst));
  std::printf("  bogie on the track model against vehicle_ref.py: %.2g of each component's largest value\n", worst);
}

namespace {

// examples/cooperrider_bogie.toml on the track model, its run `duration` long, written into dir.
std::string bogie_on_track_model(const std::filesystem::path& dir, const std::string& duration) {
  const std::string path = (dir / "bogie_track.toml").string();
  std::ifstream in(WHEELSET_SOURCE_DIR "/examples/cooperrider_bogie.toml");
  std::ofstream out(path);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("duration =", 0) == 0) line = "duration = \"" + duration + "\"";
    out << line << "\n";
    if (line == "[model]") out << "vertical = \"track\"\n";
  }
  return path;
}

}  // namespace

TEST(VehicleTrackCli, RunStabilityAndMapOnABogie) {
  const std::filesystem::path dir = test::fresh_directory(std::string(testing::TempDir()) + "vehicle_track_cli");
  const std::string scenario = bogie_on_track_model(dir, "0.3 s");
  const std::string q = " --quiet --no-progress";
  // run: the vertical columns per wheelset, the track model's quantities per wheelset
  const CommandResult run_cmd = run_wheelset("run " + scenario + " --out " + (dir / "run").string() + q);
  ASSERT_EQ(run_cmd.code, 0) << run_cmd.output;
  std::ifstream ts((dir / "run" / "timeseries.csv").string());
  std::string header;
  while (std::getline(ts, header) && header.rfind('#', 0) == 0) {}
  for (const char* c : {"wheelset1.z", "wheelset2.phi", "wheelset2.dQ_L", "wheelset1.z_b_R", "frame1.phidot"})
    EXPECT_NE(header.find(c), std::string::npos) << c;
  const nlohmann::json run = test::read_summary(dir / "run");
  EXPECT_EQ(run["status"], "completed");
  for (const char* k : {"max_unloading", "wheelset1.max_unloading", "wheelset2.max_wheel_load", "wheelset2.contact_loss_time"})
    EXPECT_TRUE(run.contains(k)) << k;
  // the leading wheelset's unbalance (0.2 mm on both wheels) loads its wheels dynamically
  EXPECT_GT(run["wheelset1.max_unloading"].get<double>(), 0.0);
  // stability: the rigid model's lateral eigenvalues and the vertical modes of §17.4
  const CommandResult st_cmd = run_wheelset("stability " + scenario + " --speeds 20:60:3 --out " + (dir / "stability").string() + q);
  ASSERT_EQ(st_cmd.code, 0) << st_cmd.output;
  const nlohmann::json st = test::read_summary(dir / "stability");
  ASSERT_TRUE(st.contains("vertical"));
  EXPECT_GE(st["vertical"]["modes"].size(), 1u);
  // map: two speeds, two GPEs, short windows
  const CommandResult map_cmd = run_wheelset("map " + scenario + " --speeds 20:40:2 --gpe '0 mm:1 mm:2' --settle 0.2 --window 0.2 --out " +
                                             (dir / "map").string() + q);
  ASSERT_EQ(map_cmd.code, 0) << map_cmd.output;
  std::ifstream map((dir / "map" / "map.csv").string());
  int rows = 0;
  for (std::string line; std::getline(map, line);)
    if (!line.empty() && line[0] != '#') ++rows;
  EXPECT_EQ(rows, 1 + 4);  // the header and the 2 x 2 points
}
