#include "wheelset/model/contact/contact_settings.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "wheelset/geometry/kalker_table.hpp"

namespace wheelset {

namespace {

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// The ranges next to PolachParameters (polach.hpp, docs/model.md §13.4).
ContactProblem check_polach(const PolachParameters& p) {
  auto in_unit = [](double v) { return std::isfinite(v) && v > 0.0 && v <= 1.0; };
  if (!in_unit(p.mu0)) return {"polach_mu0", "must be in (0, 1]"};
  if (!in_unit(p.kA)) return {"polach_kA", "must be in (0, 1]"};
  if (!(std::isfinite(p.kS) && p.kS > 0.0 && p.kS <= p.kA)) return {"polach_kS", "must be in (0, polach_kA]"};
  if (!in_unit(p.A)) return {"polach_A", "must be in (0, 1]"};
  if (!(std::isfinite(p.B) && p.B >= 0.0)) return {"polach_B", "must be >= 0"};
  return {};
}

}  // namespace

ContactProblem check_contact_values(const ContactSettings& c) {
  // Kalker's table spans Poisson's ratios 0 ... 0.5 (docs/model.md §13.1)
  if (!(std::isfinite(c.poisson) && c.poisson >= geometry::kalker_min_poisson && c.poisson <= geometry::kalker_max_poisson))
    return {"poisson", "must be in [0, 0.5]"};
  // FASTSIM needs two cells per direction for a slope; 1000 x 1000 is far past convergence
  if (c.fastsim_nx < 2 || c.fastsim_nx > 1000) return {"fastsim_nx", "must be in 2 ... 1000"};
  if (c.fastsim_ny < 2 || c.fastsim_ny > 1000) return {"fastsim_ny", "must be in 2 ... 1000"};
  return {};
}

ContactProblem check_contact_relations(const ContactSettings& c, double a_over_b) {
  if (const ContactProblem p = check_polach(c.polach); !p.key.empty()) return p;
  if (law_uses_kalker(c.law) && !geometry::kalker_table_covers(a_over_b, c.poisson))
    return {"creep_law", std::string(to_string(c.law)) + " needs parameters.a / parameters.b = " + number(a_over_b) +
                             " inside Kalker's table [" + number(geometry::kalker_min_a_over_b) + ", " +
                             number(geometry::kalker_max_a_over_b) + "]"};
  return {};
}

ContactProblem check_contact(const ContactSettings& c, double a_over_b) {
  if (ContactProblem p = check_contact_values(c); !p.key.empty()) return p;
  return check_contact_relations(c, a_over_b);
}

}  // namespace wheelset
