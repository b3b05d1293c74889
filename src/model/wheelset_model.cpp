#include "wheelset/model/wheelset_model.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "wheelset/model/unbalance.hpp"

namespace wheelset {

Model make_model(const Parameters& p, double speed) {
  return make_model(p, speed, WheelProfile(p.r0, p.n_seg), WheelProfile(p.r0, p.n_seg));
}

Model make_model(const Parameters& p, double speed, WheelProfile left, WheelProfile right) {
  Model m;
  m.p = p;
  m.v = speed;
  m.profile[LEFT] = std::move(left);
  m.profile[RIGHT] = std::move(right);
  m.m = 2.0 * p.m_w;
  m.inv_m = 1.0 / m.m;
  m.inv_I = 1.0 / p.I;
  m.inv_v = 1.0 / speed;
  // docs/model.md §1: rbar is the mean of both wheels' mean radii (r0 when new).
  m.rbar = 0.5 * (m.profile[LEFT].mean_radius() + m.profile[RIGHT].mean_radius());
  m.inv_rbar = 1.0 / m.rbar;
  m.Omega = speed / m.rbar;
  m.half_radius_difference = 0.5 * p.radius_difference;
  m.F_c[LEFT] = unbalance_magnitude(p.m_w, p.e_L, m.Omega);
  m.F_c[RIGHT] = unbalance_magnitude(p.m_w, p.e_R, m.Omega);
  m.cos_beta = std::cos(p.beta);
  m.sin_beta = std::sin(p.beta);
  m.two_s_x = 2.0 * p.s_x;
  m.two_k_x = 2.0 * p.k_x;
  m.two_s_y = 2.0 * p.s_y;
  m.two_k_y = 2.0 * p.k_y;
  m.yaw_stiffness = 2.0 * p.s_x * p.d * p.d;
  m.yaw_damping = 2.0 * p.k_x * p.d * p.d;
  m.creep = make_creep_constants(p.G, p.a, p.b, p.h1, p.h2, p.mu);
  m.contact = make_contact_constants(p, speed);
  m.track = make_track_constants(p);
  m.round_wheels = m.profile[LEFT].is_round() && m.profile[RIGHT].is_round() &&
                   m.profile[LEFT].mean_radius() == m.profile[RIGHT].mean_radius();
  m.irregularity = make_track_irregularity(p.irregularity);
  return m;
}

ContactConstants make_contact_constants(const Parameters& p, double speed) {
  ContactConstants c;
  c.settings = p.contact;
  // the profiles' table runs on the general path (docs/model.md §27)
  c.general = !p.contact.is_default_path() || p.contact_table != nullptr;
  c.spin = p.contact.spin && law_has_spin(p.contact.law);
  c.vj = make_creep_constants(p.G, p.a, p.b, p.h1, p.h2, p.mu);
  if (law_uses_kalker(p.contact.law)) c.kalker = geometry::kalker_coefficients(p.a / p.b, p.contact.poisson);
  c.a0 = p.a;
  c.b0 = p.b;
  c.G = p.G;
  c.mu = p.mu;
  c.N0 = p.N0;
  c.speed = speed;
  // contact angle of the cone (docs/model.md §14): tan(gamma) = lambda
  const double gamma = std::atan(p.lambda);
  c.sin_gamma = std::sin(gamma);
  c.cos_gamma = std::cos(gamma);
  return c;
}

double rotation_period(const Model& m) { return 2.0 * std::numbers::pi / m.Omega; }

}  // namespace wheelset
