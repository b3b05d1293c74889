#pragma once
// The constant description of one simulated wheelset: parameters, speed, wheel radius
// profiles, and the constants derived from them, folded once so that the right-hand
// side does no repeated arithmetic. Built by make_model(); never changed during a run
// (the wear loop builds a new Model after each wear step).

#include "wheelset/model/contact/creep_force.hpp"
#include <memory>

#include "wheelset/model/contact/wheel_creep.hpp"
#include "wheelset/model/parameters.hpp"
#include "wheelset/model/track/constants.hpp"
#include "wheelset/model/wheel_profile.hpp"

namespace wheelset {

enum Wheel : int { LEFT = 0, RIGHT = 1 };
inline constexpr double wheel_sign[2] = {+1.0, -1.0};  // s_L, s_R (docs/model.md §1)

struct Model {
  Parameters p;
  double v = 0.0;  // forward speed [m/s]
  WheelProfile profile[2] = {WheelProfile(0.4572, 60), WheelProfile(0.4572, 60)};

  // derived constants
  double m = 0.0;           // wheelset mass 2*m_w [kg]
  double inv_m = 0.0;       // [1/kg]
  double inv_I = 0.0;       // [1/(kg m^2)]
  double inv_v = 0.0;       // [s/m]
  double rbar = 0.0;        // reference rolling radius [m]
  double inv_rbar = 0.0;    // [1/m]
  double Omega = 0.0;       // wheel spin rate v/rbar [rad/s]
  double half_radius_difference = 0.0;  // Delta r0 / 2, added to the left wheel's radius, taken from the right's (docs/model.md §1.1) [m]
  double F_c[2] = {0, 0};   // unbalance force magnitudes [N]
  double cos_beta = 1.0, sin_beta = 0.0;
  double two_s_x = 0, two_k_x = 0, two_s_y = 0, two_k_y = 0;  // [N/m], [N s/m]
  double yaw_stiffness = 0.0;  // 2 s_x d^2 [N m/rad]
  double yaw_damping = 0.0;    // 2 k_x d^2 [N m s/rad]
  CreepConstants creep{};     // the paper's law at the static load (docs/model.md §4)
  ContactConstants contact{};  // the chosen contact model (docs/model.md §14)
  TrackConstants track{};      // the track model's (used with [model] vertical = "track", docs/model.md §17)
  bool round_wheels = true;
  // the track's irregularities at s = v t - track_offset (docs/model.md §28); null on the ideal track
  std::shared_ptr<const TrackIrregularity> irregularity;
  // distance of this wheelset behind the point at s = v t [m]: 0 for one wheelset, a
  // vehicle's wheelset i sits a_i behind its leading one (docs/model.md §29.12)
  double track_offset = 0.0;
};

// Builds a model for new (round, radius r0) wheels. The parameters are trusted: they come
// from a validated Scenario, or validate(p) was called on them where they were made; the
// speed [m/s] is > 0 (checked where it entered, a scenario or an option's range).
Model make_model(const Parameters& p, double speed);
// Builds a model with given wheel profiles (both with p.n_seg segments).
Model make_model(const Parameters& p, double speed, WheelProfile left, WheelProfile right);

// The contact constants of Parameters::contact at forward speed `speed` [m/s].
ContactConstants make_contact_constants(const Parameters& p, double speed);

// Rotation period of the wheels 2*pi/Omega [s].
double rotation_period(const Model& m);

}  // namespace wheelset
