#pragma once
// Rigid wheel-rail contact of a wheelset on straight track over its lateral displacement
// (docs/model.md §26.2-§26.3). Yaw is neglected: each wheel's contact is searched in the
// plane of the axle, as contact tables usually are.
//
// Track frame: Y lateral, positive toward the left rail, Z up; the wheelset displaced by
// y (positive to the left), its axle centre at height z, rolled by phi (positive raises
// the left wheel). Both rails have one profile, mirrored for the left.

#include <optional>
#include <vector>

#include "wheelset/geometry/profile.hpp"

namespace wheelset::geometry {

struct TrackLayout {
  double inclination = 0.02499479361892016;      // rail inclination angle [rad] (1:40)
  double gauge = 1.435;                 // between the gauge points [m]
  double gauge_depth = 0.014;           // of the gauge points below the crown [m]
  double flange_back_distance = 1.360;  // between the wheels' flange backs [m]
  double nominal_radius = 0.46;         // r0 at the tape circle [m]
};

struct WheelsetProfiles {
  Profile wheel_L, wheel_R, rail;
};

// One contact point of one wheel.
struct ContactPoint {
  double y_rail = 0;   // on the inclined rail from its crown, positive toward the track centre [m]
  double y_wheel = 0;  // on the wheel from the tape circle, negative toward the flange [m]
  double r = 0;        // rolling radius [m]
  double gamma = 0;    // contact angle to the track plane, positive when the surface rises
                       // toward the track centre (tread, flange) [rad]
  double gap = 0;      // vertical gap (0 at the contact; a second point's may be > 0) [m]
  // Hertz (docs/model.md §26.5): the relative curvatures along the rolling direction (A)
  // and across it (B) [1/m], and the semi-axes along (a) and across (b) [m] under the
  // table's wheel load; NaN where the contact is not Hertzian (B <= 0: conformal).
  double A = 0, B = 0;
  double a = 0, b = 0;
  // Kalker's creepage coefficients of the linear theory at this patch's a/b and the
  // table's Poisson's ratio (docs/model.md §26.5, §13.1) [-]; NaN where a, b are, or where
  // a/b lies outside Kalker's table [0.1, 10].
  double C11 = 0, C22 = 0, C23 = 0, C33 = 0;
};

struct WheelContact {
  ContactPoint first;                 // the point that carries the wheel (the smallest gap)
  std::optional<ContactPoint> second; // the other point of a two-point contact
  int n_contacts() const { return second ? 2 : 1; }
};

struct ContactRow {
  double y = 0;        // lateral displacement [m]
  double delta_r = 0;  // r_L - r_R [m]
  double roll = 0;     // [rad]
  double z = 0;        // axle centre height relative to the centred wheelset [m]
  WheelContact L, R;
};

struct ContactTable {
  std::vector<ContactRow> rows;   // increasing y; the two-point rows between the grid's
  std::vector<double> jumps;      // y where a contact point jumps (two-point contact) [m]
  double rail_crown_Y = 0;        // |Y| of the rails' crowns [m]
  double tape_circle_Y = 0;       // |Y| of the wheels' tape circles in the wheelset [m]
};

struct TableSettings {
  double step = 5e-5;         // [m]
  double half_range = 0.012;  // [m]
  // for the Hertz semi-axes (docs/model.md §26.5): the vertical load of one wheel [N] and
  // the contact modulus E* = E / (2 (1 - nu^2)) = G / (1 - nu) of two steel bodies [Pa]
  // (the defaults: the model's N0, G and Poisson's ratio 0.28)
  double wheel_load = 66.67e3;
  double contact_modulus = 8.08e10 / (1.0 - 0.28);
  double poisson = 0.28;  // for Kalker's coefficients of each patch [-], in [0, 0.5]
};

// A prepared wheelset on its track: the inclined rail, the gauge points and the wheels'
// lateral positions. Throws ProfileError when the rail does not reach the gauge depth, or
// a wheel does not touch its rail in the centred position.
class ContactGeometry {
 public:
  ContactGeometry(const WheelsetProfiles& profiles, const TrackLayout& layout);
  // The rigid contact at lateral displacement y [m]; z relative to the centred wheelset.
  ContactRow solve(double y) const;
  // solve() over -half_range ... half_range and the jumps located between the grid points.
  ContactTable table(const TableSettings& settings) const;

  // The profiles of the centred wheelset in the track frame, for figures: Y [m] lateral
  // (positive to the left), Z [m] up from the inclined rail's crown; sigma = +1 the left
  // wheel and rail, -1 the right. The profiles' own points, placed as solve(0) places them.
  struct Outline {
    std::vector<double> Y, Z;
  };
  Outline centred_wheel(int sigma) const;
  Outline rail_outline(int sigma) const;

  const Profile& inclined_rail() const { return rail_; }
  double rail_crown_Y() const { return rail_Y_; }
  double tape_circle_Y() const { return tape_Y_; }
  const TrackLayout& layout() const { return layout_; }

  // A local minimum of one wheel's gap over the wheel's y; sigma = +1 left, -1 right.
  struct Minimum {
    double s, gap;
  };
  std::vector<Minimum> gap_minima(int sigma, double y, double zc, double phi) const;

 private:
  struct Solved {
    double zc, phi;
  };
  Solved solve_pose(double y) const;
  ContactPoint point(int sigma, double y, double zc, double phi, double s, double gap) const;
  double gap(int sigma, double y, double zc, double phi, double s) const;
  double gap_slope(int sigma, double y, double phi, double s) const;  // d gap / ds
  double locate(int sigma, double y, double phi, double s) const;     // a minimum, to 1e-15 m
  ContactRow row(double y, const Solved& pose, double z0, double two_point_gap) const;
  // the row at a located jump of side sigma's point from s_a to s_b, with both points
  ContactRow two_point_row(double y, int sigma, double s_a, double s_b) const;
  const Profile& wheel(int sigma) const { return sigma > 0 ? wheel_L_ : wheel_R_; }

  Profile wheel_L_, wheel_R_, rail_;
  TrackLayout layout_;
  double rail_Y_ = 0, tape_Y_L_ = 0, tape_Y_R_ = 0, tape_Y_ = 0, z0_ = 0;
};

// The Delta r(y) of a table's grid rows (the jump rows left out), for conicity.hpp.
struct DeltaR;  // conicity.hpp
DeltaR delta_r_of(const ContactTable& table);

// The first y beyond the centre where a wheel's contact angle (of its first point, or of a
// two-point row's second) exceeds 45 deg: its flange contact (docs/model.md §26.3, §27.4).
// sigma = +1 the left wheel (y > 0), -1 the right (y < 0) [m]; NaN: none in the table.
double flange_contact_begins(const ContactTable& table, int sigma);

}  // namespace wheelset::geometry
