#include "wheelset/results/scenario_toml.hpp"

#include <cstdio>

#include "wheelset/input/units.hpp"
#include "wheelset/results/number_format.hpp"

namespace wheelset::io {

namespace {

// "<shortest> <SI unit>" as a string, which the reader parses with the same from_chars;
// an SI unit has the factor 1, so the value reads back exactly.
std::string quantity(double v, std::string_view kind) {
  std::string t = format_number(v);
  if (kind != "dimensionless") t.append(" ").append(units::si_unit(kind));
  return toml_basic_string(t);
}

class Writer {
 public:
  void section(const char* name) { text_ += std::string(text_.empty() ? "" : "\n") + "[" + name + "]\n"; }
  void key(std::string_view k, const std::string& value) { text_.append(k).append(" = ").append(value) += '\n'; }
  void number(std::string_view k, double v, std::string_view kind) { key(k, quantity(v, kind)); }
  void integer(std::string_view k, long v) { key(k, std::to_string(v)); }
  void boolean(std::string_view k, bool v) { key(k, v ? "true" : "false"); }
  std::string text() && { return std::move(text_); }

 private:
  std::string text_;
};

std::string harmonics_text(const std::vector<ProfileHarmonic>& hs) {
  std::string t;
  for (const ProfileHarmonic& h : hs)
    t += (t.empty() ? "" : "; ") + std::to_string(h.order) + ": " + format_number(h.amplitude) + " m, " +
         format_number(h.phase) + " rad";
  return t;
}

void write_run(Writer& w, const Scenario& s) {
  w.section("parameters");
  for (const ParameterInfo& info : parameter_table()) {
    if (info.field == nullptr) w.integer(info.name, s.parameters.n_seg);
    else w.number(info.name, s.parameters.*(info.field), info.dimension);
  }
  const ContactSettings& c = s.parameters.contact;
  w.section("contact");
  w.key("creep_law", toml_basic_string(to_string(c.law)));
  w.key("patch", toml_basic_string(to_string(c.patch)));
  w.boolean("spin", c.spin);
  w.number("poisson", c.poisson, "dimensionless");
  w.integer("fastsim_nx", c.fastsim_nx);
  w.integer("fastsim_ny", c.fastsim_ny);
  w.number("polach_mu0", c.polach.mu0, "dimensionless");
  w.number("polach_kA", c.polach.kA, "dimensionless");
  w.number("polach_kS", c.polach.kS, "dimensionless");
  w.number("polach_A", c.polach.A, "dimensionless");
  w.number("polach_B", c.polach.B, "slowness");
  // the track vertical model (docs/model.md §17); the rigid model's file stays as it was
  if (s.parameters.vertical.model == VerticalModel::Track) {
    w.section("model");
    w.key("vertical", toml_basic_string(to_string(s.parameters.vertical.model)));
    w.section("vertical");
    for (const VerticalKeyInfo& info : vertical_key_table())
      w.number(info.name, s.parameters.vertical.*info.field, info.dimension);
  }
  w.section("initial");
  const char* kinds[state_size] = {"length", "length", "angle", "speed", "speed", "angular_velocity"};
  for (int i = 0; i < state_size; ++i) w.number(state_names[i], s.initial[i], kinds[i]);
  w.section("run");
  w.number("speed", s.speed, "speed");
  w.number("duration", s.duration, "time");
  w.number("derail_limit", s.derail_limit, "length");
  w.section("integrator");
  const IntegratorSettings& in = s.integrator;
  w.key("method", toml_basic_string(to_string(in.method)));
  // an adaptive dopri5 whose dt was not set chooses its first step; every other run uses dt
  if (in.dt_given || !in.adaptive || in.method != Method::DormandPrince) w.number("dt", in.dt, "time");
  w.number("rtol", in.rtol, "dimensionless");
  w.number("atol", in.atol, "dimensionless");
  w.number("max_step", in.max_step, "time");
  w.boolean("adaptive", in.adaptive);
  w.boolean("locate_events", in.locate_events);
  w.section("output");
  w.number("interval", s.output_interval, "time");
}

void write_wear(Writer& w, const WearSettings& ws) {
  w.section("wear");
  w.number("distance", ws.distance, "distance");
  w.number("max_depth_per_step", ws.max_depth, "length");
  w.integer("n_rev", ws.n_rev);
  w.integer("settle_revolutions", ws.settle_revolutions);
  w.integer("resettle_revolutions", ws.resettle_revolutions);
  w.boolean("newton_resettle", ws.newton_resettle);
  w.number("output_interval", ws.output_interval, "distance");
  w.number("gpe_angle", ws.gpe_angle, "angle");
  w.integer("max_steps", ws.max_steps);
  w.number("checkpoint_interval", ws.checkpoint_interval, "time");
  w.boolean("contact_filter", ws.contact_filter);
  w.boolean("limits", ws.limits.enabled);
  w.number("limit_oor", ws.limits.oor, "length");
  w.number("limit_harmonic", ws.limits.harmonic, "length");
  w.number("limit_radius_loss", ws.limits.radius_loss, "length");
  w.boolean("reprofile", ws.reprofile);
  w.number("machining_allowance", ws.machining_allowance, "length");
  const char* side[2] = {"L", "R"};
  for (int j = 0; j < 2; ++j) {
    w.number(std::string("radius_offset_") + side[j], ws.radius_offset[j], "length");
    if (!ws.harmonics[j].empty()) w.key(std::string("harmonics_") + side[j], toml_basic_string(harmonics_text(ws.harmonics[j])));
    if (!ws.measured_profile[j].empty()) w.key(std::string("profile_") + side[j], toml_basic_string(ws.measured_profile[j]));
  }
}

}  // namespace

std::string toml_basic_string(const std::string& text) {
  std::string q = "\"";
  for (const char ch : text) {
    const unsigned char u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      q += '\\';
      q += ch;
    } else if (ch == '\n') {
      q += "\\n";
    } else if (ch == '\t') {
      q += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", u);
      q += b;
    } else {
      q += ch;
    }
  }
  return q + "\"";
}

std::string scenario_toml(const Scenario& s) {
  Writer w;
  w.section("scenario");
  w.key("name", toml_basic_string(s.name));
  w.key("description", toml_basic_string(s.description));
  write_run(w, s);
  write_wear(w, s.wear);
  return std::move(w).text();
}

}  // namespace wheelset::io
