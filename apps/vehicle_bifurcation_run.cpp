// `wheelset bifurcation` on a bogie or a car (docs/model.md §29.13).
#include "vehicle_bifurcation_run.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "interrupt.hpp"
#include "wheelset/analysis/vehicle_bifurcation.hpp"
#include "wheelset/analysis/vehicle_stability.hpp"
#include "wheelset/io/atomic_file.hpp"
#include "wheelset/io/csv.hpp"
#include "wheelset/results/parameters_json.hpp"

namespace wheelset::app {

namespace {

// The wheelset and the wheel of the largest |Y/Q| of a point (the worst wheel for safety).
int worst_yq_wheelset(const VehicleAttractorResult& r) {
  int worst = 0;
  for (std::size_t i = 1; i < r.wheelset.size(); ++i)
    if (r.wheelset[i].envelope.max_YQ > r.wheelset[std::size_t(worst)].envelope.max_YQ) worst = int(i);
  return worst + 1;
}

std::vector<std::string> csv_columns(int n_wheelsets, const std::vector<VehicleAttractorResult::BodyPeak>& bodies) {
  std::vector<std::string> c = {"speed", "direction", "hunting", "derailed", "max_abs_y", "max_YQ", "max_SumY",
                                "wheel_lift", "worst_YQ_wheelset"};
  for (int i = 1; i <= n_wheelsets; ++i) {
    const std::string w = "wheelset" + std::to_string(i);
    for (const char* q : {".max_y", ".max_YQ", ".max_SumY", ".hunting"}) c.push_back(w + q);
  }
  for (const auto& b : bodies)
    for (const char* q : {".max_y", ".max_psi", ".max_phi"}) c.push_back(b.body + q);
  return c;
}

nlohmann::ordered_json point_json(const VehicleSweepPoint& p) {
  nlohmann::ordered_json j;
  j["speed"] = p.speed;
  j["direction"] = p.down ? "down" : "up";
  j["hunting"] = p.run.worst.hunting;
  j["derailed"] = p.run.worst.derailed;
  for (std::size_t i = 0; i < p.run.wheelset.size(); ++i) {
    const std::string w = "wheelset" + std::to_string(i + 1);
    j[w + ".max_y"] = p.run.wheelset[i].envelope.max_abs_y;
    j[w + ".max_YQ"] = p.run.wheelset[i].envelope.max_YQ;
  }
  for (const auto& b : p.run.bodies) {
    j[b.body + ".max_y"] = b.max_y;
    j[b.body + ".max_psi"] = b.max_psi;
    j[b.body + ".max_phi"] = b.max_phi;
  }
  // the safety criteria over the worst wheel (§29.5a)
  j["max_abs_y"] = p.run.worst.envelope.max_abs_y;
  j["max_YQ"] = p.run.worst.envelope.max_YQ;
  j["max_SumY"] = p.run.worst.envelope.max_SumY;
  j["wheel_lift"] = p.run.worst.envelope.wheel_lift;
  j["worst_YQ_wheelset"] = worst_yq_wheelset(p.run);
  return j;
}

}  // namespace

int run_vehicle_bifurcation(const Scenario& s, const VehicleBifurcationRequest& r, const std::string& out, bool quiet) {
  const Parameters& p = s.parameters;
  const int n = wheelset_count(p.vehicle.vehicle);
  AttractorOptions ao = r.attractor;
  ao.stop = &interrupt_flag();
  std::vector<VehicleSweepPoint> all;
  if (r.direction != "down") {
    auto up = vehicle_speed_sweep(p, r.speeds, false, rest_state(), ao, {}, true);
    all.insert(all.end(), up.begin(), up.end());
  }
  if (r.direction != "up" && !interrupted()) {
    const std::vector<double> rev(r.speeds.rbegin(), r.speeds.rend());
    auto down = vehicle_speed_sweep(p, rev, true, hunting_state(p, r.y0), ao);
    all.insert(all.end(), down.begin(), down.end());
  }
  const bool forced = vehicle_has_gpe(p);

  // the linear v_cr of the centred vehicle (§29.6) and the ramp from 5 m/s above it (§10.2)
  const double v_top = std::max(600.0, *std::max_element(r.speeds.begin(), r.speeds.end()));  // [m/s]
  const VehicleCriticalSpeed lin = vehicle_linear_critical_speed(p, p.vehicle, 1.0, v_top, 200, 1e-4);
  RampResult ramp;
  bool ramped = false;
  if (r.ramp && !forced && lin.found && !interrupted()) {
    RampOptions ro;
    ro.tol = 0.02;
    ro.attractor.stop = &interrupt_flag();
    ro.attractor.derail_limit = ao.derail_limit;
    ramp = vehicle_ramp_down(p, lin.v_cr + 5.0, ro);
    ramped = true;
  }
  const bool stopped = interrupted();
  const std::filesystem::path dir(out);
  std::filesystem::create_directories(dir);
  if (!all.empty()) {
    io::write_csv((dir / "vehicle_bifurcation.csv").string(), csv_columns(n, all.front().run.bodies), all,
                  [](io::CsvRow& row, const VehicleSweepPoint& q) {
                    const SafetyEnvelope& e = q.run.worst.envelope;
                    row.number(q.speed).text(q.down ? "down" : "up").flag(q.run.worst.hunting).flag(q.run.worst.derailed);
                    row.number(e.max_abs_y).number(e.max_YQ).number(e.max_SumY).flag(e.wheel_lift).integer(worst_yq_wheelset(q.run));
                    for (const AttractorResult& w : q.run.wheelset)
                      row.number(w.envelope.max_abs_y).number(w.envelope.max_YQ).number(w.envelope.max_SumY).flag(w.hunting);
                    for (const auto& b : q.run.bodies) row.number(b.max_y).number(b.max_psi).number(b.max_phi);
                  });
  }
  nlohmann::ordered_json j;
  j["command"] = "bifurcation";
  j["scenario"] = s.source;
  j["name"] = s.name;
  j["vehicle"] = std::string(to_string(p.vehicle.vehicle));
  j["status"] = stopped ? "interrupted" : "completed";
  j["settle"] = ao.settle;
  j["window"] = ao.window;
  j["linear"] = {{"found", lin.found}, {"v_cr", lin.v_cr}, {"frequency_hz", lin.frequency_hz}, {"moves_most", lin.moves_most}};
  if (ramped) {
    nlohmann::ordered_json nl;
    nl["found"] = ramp.found;
    nl["message"] = ramp.message;
    nl["v_lim"] = ramp.v_lim;
    nl["v_persist"] = ramp.v_persist;
    nl["v_died"] = ramp.v_died;
    nl["amplitude_at_v_persist"] = ramp.amplitude_at_v_persist;
    nl["ramp_start"] = lin.v_cr + 5.0;
    nl["ramp_tolerance"] = 0.02;
    nlohmann::ordered_json rp = nlohmann::ordered_json::array();
    for (const RampPoint& q : ramp.points)
      rp.push_back({{"speed", q.speed}, {"max_abs_y", q.amplitude}, {"limit_amplitude", q.limit_amplitude},
                    {"persists", q.persists}});
    nl["ramp"] = rp;
    j["nonlinear"] = nl;
  }
  nlohmann::ordered_json pts = nlohmann::ordered_json::array();
  for (const VehicleSweepPoint& q : all) pts.push_back(point_json(q));
  j["speeds"] = pts;
  j["input"] = results::parameters_json(p);
  io::write_file_atomically((dir / "summary.json").string(), j.dump(2) + "\n");
  if (stopped) {
    std::fprintf(stderr, "wheelset: interrupted after %zu speeds; wrote the finished ones to %s\n", all.size(), out.c_str());
    return exit_interrupted;
  }
  if (quiet) return exit_ok;
  std::printf("wheelset bifurcation: %s, %zu runs; linear v_cr %.4f m/s", std::string(to_string(p.vehicle.vehicle)).c_str(),
              all.size(), lin.v_cr);
  if (ramped && ramp.found) std::printf(", nonlinear v_lim %.3f m/s (%s)", ramp.v_lim, ramp.message.c_str());
  else if (ramped) std::printf(", nonlinear: %s", ramp.message.c_str());
  std::printf("\n  wrote %s/{vehicle_bifurcation.csv,summary.json}\n", out.c_str());
  return exit_ok;
}

}  // namespace wheelset::app
