#include "wheelset/results/creep_json.hpp"

#include <stdexcept>

#include "wheelset/io/json_file.hpp"

namespace wheelset::results {

namespace {

nlohmann::ordered_json settings_json(const CreepPatch& patch) {
  const ContactConstants& k = patch.constants;
  const ContactSettings& s = k.settings;
  nlohmann::ordered_json j{{"creep_law", to_string(s.law)}, {"a", k.a0}, {"b", k.b0}, {"N", patch.N},
                           {"mu", k.mu},  {"G", k.G},   {"nu", s.poisson}, {"speed", k.speed}};
  if (s.law == CreepLaw::vermeulen_johnson) j["vermeulen_johnson"] = {{"h1", patch.h1}, {"h2", patch.h2}};
  if (law_uses_kalker(s.law))
    j["kalker"] = {{"C11", k.kalker.C11}, {"C22", k.kalker.C22}, {"C23", k.kalker.C23}, {"C33", k.kalker.C33}};
  if (s.law == CreepLaw::polach)
    j["polach"] = {{"mu0", s.polach.mu0}, {"kA", s.polach.kA}, {"kS", s.polach.kS}, {"A", s.polach.A}, {"B", s.polach.B}};
  if (s.law == CreepLaw::fastsim) j["fastsim"] = {{"nx", s.fastsim_nx}, {"ny", s.fastsim_ny}};
  return j;
}

double number_at(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_number()) throw std::runtime_error(where + ": \"" + key + "\" is missing or not a number");
  return j[key].get<double>();
}

}  // namespace

nlohmann::ordered_json creep_document(const CreepPatch& patch, const CreepPoint& r,
                      const std::optional<CreepSweep>& sweep) {
  nlohmann::ordered_json j{{"Fx", io::json_number(r.Fx)},
                           {"Fy", io::json_number(r.Fy)},
                           {"Mz", io::json_number(r.Mz)},
                           {"Fx_over_muN", io::json_number(r.Fx_over_muN)},
                           {"Fy_over_muN", io::json_number(r.Fy_over_muN)},
                           {"xi_x", r.xi_x},
                           {"xi_y", r.xi_y},
                           {"phi", r.phi},
                           {"settings", settings_json(patch)}};
  if (sweep) j["sweep"] = {{"creepage", to_string(sweep->swept)}, {"from", sweep->from}, {"to", sweep->to}, {"n", sweep->n}};
  return j;
}

void write_creep_json(const std::string& path, const CreepPatch& patch, const CreepPoint& r,
                      const std::optional<CreepSweep>& sweep) { io::write_json_file(path, creep_document(patch, r, sweep)); }

CreepJson read_creep_json(const std::string& path) {
  const nlohmann::json j = io::read_json_file(path);
  if (!j.is_object() || !j.contains("settings") || !j["settings"].is_object())
    throw std::runtime_error(path + ": no object \"settings\" (not a creep.json)");
  CreepJson c;
  CreepPoint& r = c.point;
  r.Fx = io::number_or_nan(j, "Fx"), r.Fy = io::number_or_nan(j, "Fy"), r.Mz = io::number_or_nan(j, "Mz");
  r.Fx_over_muN = io::number_or_nan(j, "Fx_over_muN"), r.Fy_over_muN = io::number_or_nan(j, "Fy_over_muN");
  r.xi_x = number_at(j, "xi_x", path), r.xi_y = number_at(j, "xi_y", path), r.phi = number_at(j, "phi", path);
  const nlohmann::json& s = j["settings"];
  const std::string where = path + ": settings";
  if (!s.contains("creep_law") || !s["creep_law"].is_string() || !parse_creep_law(s["creep_law"].get<std::string>(), c.law))
    throw std::runtime_error(where + ": \"creep_law\" is missing or not a creep law");
  c.a = number_at(s, "a", where), c.b = number_at(s, "b", where), c.N = number_at(s, "N", where);
  c.mu = number_at(s, "mu", where), c.G = number_at(s, "G", where), c.nu = number_at(s, "nu", where);
  c.speed = number_at(s, "speed", where);
  if (s.contains("kalker")) {
    const nlohmann::json& k = s["kalker"];
    const std::string kw = where + ": kalker";
    c.kalker = geometry::KalkerCoefficients{number_at(k, "C11", kw), number_at(k, "C22", kw), number_at(k, "C23", kw),
                                  number_at(k, "C33", kw)};
  }
  if (j.contains("sweep")) {
    const nlohmann::json& w = j["sweep"];
    const std::string ww = path + ": sweep";
    CreepSweep sw;
    if (!w.contains("creepage") || !w["creepage"].is_string() || !parse_creepage(w["creepage"].get<std::string>(), sw.swept))
      throw std::runtime_error(ww + ": \"creepage\" is missing or not xi_x, xi_y or phi");
    sw.from = number_at(w, "from", ww), sw.to = number_at(w, "to", ww);
    sw.n = static_cast<int>(number_at(w, "n", ww));
    c.sweep = sw;
  }
  return c;
}

}  // namespace wheelset::results
