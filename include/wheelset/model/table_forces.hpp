#pragma once
// The forces on the profiles' contact table under Vermeulen-Johnson's law (docs/model.md
// §27.3, §27.4, §27.9), generic over the number type Real (model/number.hpp) and the model's
// constants M, as the paper's forces of model/equations_of_motion.hpp: with double and Model
// it is the scalar path's table right-hand side, with the SIMD lanes' types the lanes'
// (src/lanes/table_lane_step-inl.hpp), so both are one text (docs/architecture.md, "Physics
// for the scalar path and the lanes"). The lookup and the law's constants come through hooks
// (table_contact, table_law) that each number type defines. Included by
// model/equations_of_motion.hpp after the types and hooks it reads (ForcesOf, mass_angles,
// centred_radii); include that header, not this one.

#include <array>
#include <cmath>

#include "wheelset/model/contact/creep_force.hpp"
#include "wheelset/model/contact_table_lookup.hpp"
#include "wheelset/model/number.hpp"
#include "wheelset/model/state.hpp"
#include "wheelset/model/unbalance.hpp"
#include "wheelset/model/wheelset_model.hpp"

namespace wheelset {

// Whether model m's table runs take this generic text: Vermeulen-Johnson's law (no spin) on
// each contact's patch (fixed or Hertz, §27.9), or on §2's fixed patch where the table has
// no semi-axes (§27.8). Every other law on a table goes through the dispatcher (§14).
inline bool table_forces_are_generic(const Model& m) noexcept {
  const ContactTableLookup* t = m.p.contact_table.get();
  return t != nullptr && m.contact.settings.law == CreepLaw::vermeulen_johnson && !m.contact.spin &&
         (t->has_patch() || m.contact.settings.is_default_path());
}

// The scalar path's hooks. The table at each wheel's displacement relative to its own rail
// (§28.5); Vermeulen-Johnson's law reads no spin coefficients (§27.9).
[[gnu::always_inline]] inline TableContact table_contact(const Model& m, const std::array<double, 2>& y_rail) noexcept {
  return m.p.contact_table->at(y_rail[LEFT], y_rail[RIGHT], false);
}
// The law's constants on a table's patch: G pi [N/m^2], mu [-], and whether the patch follows
// the normal load (§27.9).
struct TableLaw {
  double G_pi, mu;
  bool hertz;
};
inline TableLaw table_law(const Model& m) noexcept {
  return {m.contact.G * 3.14159265358979323846, m.contact.mu, m.contact.settings.patch == PatchModel::hertz};
}

// Vermeulen-Johnson's constants of a table's patch (semi-axes a, b [m], Kalker's C11, C22 at
// a/b), table_creep_constants's operations: h_i = pi / C_ii, so that the law's linear
// coefficients G pi a b / h_i are Kalker's G a b C_ii (§27.9).
template <class Real, class Law>
[[gnu::always_inline]] inline CreepConstantsOf<Real> table_patch_constants(const Law& law, Real a, Real b, Real C11,
                                                                          Real C22) noexcept {
  constexpr double pi = 3.14159265358979323846;
  const Real Gpiab = law.G_pi * a * b;
  return {Gpiab, 1.0 / (pi / C11), 1.0 / (pi / C22), law.mu, Gpiab / law.mu, Gpiab / 3.0, Gpiab / 27.0};
}

// c blended lane by lane: where `on`, c scaled by `scale` as scaled_creep_constants scales it.
template <class Real, class Mask>
[[gnu::always_inline]] inline void scale_where(CreepConstantsOf<Real>& c, Mask on, Real scale) noexcept {
  c.Gpiab = select(on, c.Gpiab * scale, c.Gpiab);
  c.Gpiab_over_mu = select(on, c.Gpiab_over_mu * scale, c.Gpiab_over_mu);
  c.Gpiab_third = select(on, c.Gpiab_third * scale, c.Gpiab_third);
  c.Gpiab_27th = select(on, c.Gpiab_27th * scale, c.Gpiab_27th);
}

template <class Real, class Mask>
[[gnu::always_inline]] inline CreepConstantsOf<Real> blend(Mask on, const CreepConstantsOf<Real>& a,
                                                           const CreepConstantsOf<Real>& b) noexcept {
  return {select(on, a.Gpiab, b.Gpiab),           select(on, a.inv_h1, b.inv_h1),
          select(on, a.inv_h2, b.inv_h2),         select(on, a.mu, b.mu),
          select(on, a.Gpiab_over_mu, b.Gpiab_over_mu), select(on, a.Gpiab_third, b.Gpiab_third),
          select(on, a.Gpiab_27th, b.Gpiab_27th)};
}

// Every force at state x and time t [s] on the table (docs/model.md §27.3-27.5): rolling radii
// and contact angles of each wheel at its displacement y_rail relative to its rail [m], the
// normal load N_j = Q_j sec(gamma_j) from the vertical load Q_j = normal_load_of(j, ub) and its
// lateral component -s_j Q_j tan(gamma_j), the creep force on the contact's own patch (fixed or
// following N_j, §27.9) or on §2's patch where the table has none; no dead band and spring: the
// flange is the table's contact (§27.4). s_th, c_th: sin and cos of the left mass angle.
template <class M, class StateT, class Real, class Branch, class NormalLoadOf>
[[gnu::always_inline]] inline void evaluate_table_forces_on(const M& m, const StateT& x, Real t, Real s_th, Real c_th,
                                                            const std::array<Real, 2>& y_rail,
                                                            ForcesOf<Real, Branch>& f,
                                                            NormalLoadOf&& normal_load_of) noexcept {
  using std::sqrt, std::cbrt;
  const auto& p = m.p;
  const auto [ma, xi_x_common, yaw_term, xi_y, R] = creepage_base(m, x, t, s_th, c_th);
  const auto tc = table_contact(m, y_rail);
  const auto law = table_law(m);
  for (int j = 0; j < 2; ++j) {
    WheelContactOf<Real>& w = f.wheel[j];
    const double s = wheel_sign[j];
    w.r = R[j] + tc.dr[j];
    w.xi_x = xi_x_common - s * yaw_term + (m.rbar - w.r) * m.inv_rbar;
    w.xi_y = xi_y;
    const UnbalanceForceOf<Real> ub = unbalance_force(m.F_c[j], ma.sin_v[j], ma.cos_v[j]);
    w.Fcx = ub.Fcx;
    // vertical equilibrium of wheel j: N cos(gamma) = Q, the lateral component of the normal
    // force -s Q tan(gamma) (docs/model.md §27.3)
    const Real Q = normal_load_of(j, ub);
    const Real tan_g = tc.tan_gamma[j];
    const Real sec_g = sqrt(1.0 + tan_g * tan_g);
    w.N = Q * sec_g;
    w.Fn_y = -s * Q * tan_g;
    // the patch's constants at the table's point load N0 sec(gamma) (§26.5, §27.9), scaled
    // with the Hertz patch by (N / N_ref)^(2/3); without the table's patch §2's (§27.8)
    CreepConstantsOf<Real> c = m.creep;
    if (!no_lane(tc.has_patch)) {
      CreepConstantsOf<Real> own = table_patch_constants(law, tc.a[j], tc.b[j], tc.kalker[j].C11, tc.kalker[j].C22);
      if (!no_lane(law.hertz)) {
        const Real k = cbrt(w.N / (p.N0 * sec_g));
        scale_where(own, law.hertz, k * k);
      }
      c = all_lanes(tc.has_patch) ? own : blend(tc.has_patch, own, c);
    }
    // a lifted wheel (N <= 0): creep_force's zeros
    const CreepForceOf<Real> cf = creep_force(c, w.xi_x, w.xi_y, w.N);
    w.phi = 0.0;
    w.Fx = cf.Fx;
    w.Fy = cf.Fy;
    w.Mz = 0.0;
    w.u = cf.u;
  }
  f.branch = Branch{};
  f.F_flange = f.wheel[LEFT].Fn_y + f.wheel[RIGHT].Fn_y;
}

}  // namespace wheelset
