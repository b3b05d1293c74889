// The result files of a bogie's or a car's run (docs/model.md §29.5).
#include "wheelset/results/vehicle_run.hpp"

#include <numbers>

#include "wheelset/io/csv.hpp"
#include "wheelset/io/json_file.hpp"
#include "wheelset/model/vehicle/system.hpp"
#include "wheelset/results/parameters_json.hpp"
#include "wheelset/results/stability_summary_json.hpp"
#include "wheelset/results/summary_json.hpp"
#include "wheelset/results/timeseries_csv.hpp"

namespace wheelset::results {
namespace {

constexpr const char* output_names[] = {"N_L", "N_R", "YQ_L", "YQ_R", "SumY", "F_flange", "yddot"};

std::vector<std::string> body_names(Vehicle v) {
  std::vector<std::string> names;
  const int frames = wheelset_count(v) / 2;
  for (int k = 0; k < frames; ++k) names.push_back(frame_name(k));
  if (v == Vehicle::car) names.push_back("body");
  return names;
}

nlohmann::ordered_json num(double x) { return io::json_number(x); }

const std::vector<std::string> eigen_columns = {"speed", "mode", "re", "im", "frequency_hz", "damping_ratio"};

template <class Writer>  // CsvWriter or TableWriter
void write_eigen_rows(Writer& w, const std::vector<VehicleSpeedEigenvalues>& e) {
  typename Writer::Row r;
  for (const VehicleSpeedEigenvalues& at : e)
    for (std::size_t k = 0; k < at.lambda.size(); ++k) {
      const std::complex<double> l = at.lambda[k];
      const double mag = std::abs(l);
      r.clear();
      r.number(at.speed).number(double(k)).number(l.real()).number(l.imag());
      r.number(std::abs(l.imag()) / (2.0 * std::numbers::pi)).number(mag > 0.0 ? -l.real() / mag : 1.0);
      w.write(r);
    }
}

template <class Writer>
void write_timeseries_rows(Writer& w, const std::vector<std::vector<double>>& rows) {
  typename Writer::Row r;
  for (const std::vector<double>& row : rows) {
    r.clear();
    for (double v : row) r.number(v);
    w.write(r);
  }
}

}  // namespace

std::string vehicle_timeseries_comment(Vehicle v) {
  return "wheelset " + std::string(to_string(v)) + " run (docs/model.md §29.5), SI units";
}

void write_vehicle_timeseries_csv(const std::string& path, Vehicle v, const std::vector<std::vector<double>>& rows,
                                  bool vertical) {
  io::CsvWriter w(path, vehicle_timeseries_columns(v, vertical), {vehicle_timeseries_comment(v)});
  write_timeseries_rows(w, rows);
  w.commit();
}

Table vehicle_timeseries_table(Vehicle v, const std::vector<std::vector<double>>& rows, bool vertical) {
  TableWriter w(vehicle_timeseries_columns(v, vertical), {vehicle_timeseries_comment(v)});
  write_timeseries_rows(w, rows);
  return std::move(w).take();
}

void write_vehicle_eigen_csv(const std::string& path, const std::vector<VehicleSpeedEigenvalues>& e) {
  io::CsvWriter w(path, eigen_columns);
  write_eigen_rows(w, e);
  w.commit();
}

Table vehicle_eigen_table(const std::vector<VehicleSpeedEigenvalues>& e) {
  TableWriter w(eigen_columns);
  write_eigen_rows(w, e);
  return std::move(w).take();
}

std::vector<std::string> vehicle_timeseries_columns(Vehicle v, bool vertical) {
  std::vector<std::string> c = {"t"};
  for (int i = 0; i < wheelset_count(v); ++i) {
    for (std::string_view s : state_names) c.push_back(wheelset_name(i) + "." + std::string(s));
    for (const char* o : output_names) c.push_back(wheelset_name(i) + "." + o);
    if (vertical)
      for (const std::string& q : timeseries_vertical_columns()) c.push_back(wheelset_name(i) + "." + q);
  }
  for (const std::string& b : body_names(v))
    for (std::string_view s : body_state_names) c.push_back(b + "." + std::string(s));
  return c;
}

std::vector<double> vehicle_timeseries_row(Vehicle v, double t, const Eigen::VectorXd& x, const std::vector<Outputs>& o) {
  std::vector<double> row = {t};
  const int n = wheelset_count(v);
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < 6; ++c) row.push_back(x[6 * i + c]);
    const Outputs& w = o[std::size_t(i)];
    for (double value : {w.N[LEFT], w.N[RIGHT], w.YQ[LEFT], w.YQ[RIGHT], w.SumY, w.F_flange, w.yddot}) row.push_back(value);
    if (w.has_vertical)
      for (double value : timeseries_vertical_values(w)) row.push_back(value);
  }
  for (Eigen::Index k = 6 * n; k < x.size(); ++k) row.push_back(x[k]);
  return row;
}

nlohmann::ordered_json vehicle_summary_document(const Scenario& s, const VehicleRunSummary& r) {
  nlohmann::ordered_json j;
  j["wheelset_version"] = WHEELSET_VERSION;
  j["scenario"] = {{"source", s.source}, {"name", s.name}, {"description", s.description}};
  j["vehicle"] = std::string(to_string(s.parameters.vehicle.vehicle));
  j["status"] = to_string(r.status);
  j["status_time"] = num(r.status_time);
  // the safety criteria over the worst wheel (docs/model.md §29.5)
  safety_envelope_json(j, r.worst);
  const bool track_model = s.parameters.vertical.model == VerticalModel::Track;  // docs/model.md §29.16
  if (track_model) vertical_envelope_json(j, r.worst);
  j["derailed"] = r.status == RunStatus::Derailed;
  for (std::size_t i = 0; i < r.wheelset.size(); ++i) {
    const std::string w = wheelset_name(int(i));
    safety_envelope_json(j, r.wheelset[i], w + ".");
    if (track_model) vertical_envelope_json(j, r.wheelset[i], w + ".");
  }
  for (const BodyEnvelope& b : r.bodies) {
    j[b.name + ".max_y"] = num(b.max_y);
    j[b.name + ".max_psi"] = num(b.max_psi);
    j[b.name + ".max_phi"] = num(b.max_phi);
  }
  j["t_end"] = num(r.t_end);
  j["steps"] = r.steps;
  j["rejected_steps"] = r.rejected_steps;
  j["flange_events"] = r.flange_events;
  j["samples"] = r.samples;
  j["wall_time_s"] = r.wall_time_s;
  j["input"] = scenario_json(s, run_sections());
  j["units"] = "SI (m, s, kg, N, rad)";
  return j;
}

nlohmann::ordered_json vehicle_stability_document(const Scenario& s, const VehicleCriticalSpeed& c, double v_lo,
                                                  double v_hi, const VerticalModes* vertical) {
  nlohmann::ordered_json j;
  j["wheelset_version"] = WHEELSET_VERSION;
  j["scenario"] = {{"source", s.source}, {"name", s.name}, {"description", s.description}};
  j["vehicle"] = std::string(to_string(s.parameters.vehicle.vehicle));
  j["jacobian"] = "each wheelset's block analytic, the suspensions' couplings by central differences (docs/model.md §29.6)";
  j["vcr_search"] = {num(v_lo), num(v_hi)};
  j["unstable_at_vcr_min"] = c.unstable_at_v_lo;
  j["v_cr"] = c.found ? num(c.v_cr) : nlohmann::ordered_json(nullptr);
  j["hunting_frequency_hz"] = c.found ? num(c.frequency_hz) : nlohmann::ordered_json(nullptr);
  if (c.found) {
    j["critical_eigenvalue"] = {{"re", num(c.lambda.real())}, {"im", num(c.lambda.imag())}};
    nlohmann::ordered_json shape;
    for (const BodyAmplitude& b : c.shape) shape[b.body] = {{"y", num(b.y)}, {"psi", num(b.psi)}, {"phi", num(b.phi)}};
    j["mode_shape"] = shape;
    j["moves_most"] = c.moves_most;
  }
  if (vertical) j["vertical"] = vertical_modes_json(*vertical);
  j["input"] = parameters_json(s.parameters);
  j["units"] = "SI (m, s, kg, N, rad); mode shape scaled to the largest lateral amplitude 1";
  return j;
}

}  // namespace wheelset::results
