#pragma once
// A wheel or rail profile: points (y, z) in SI with an interpolant (docs/model.md §26).
//
// Conventions (one per kind, both with y positive toward the field side, away from the
// track centre):
//   wheel: y from the tape circle, z the radius above the nominal radius r0 (positive where
//          the wheel is larger: the flange has z up to its height, 28 mm for S1002);
//   rail:  y from the crown, z the height of the running surface (positive up, 0 at the crown).
// The interpolant is a natural cubic spline (C2): the principal curvature of a contact
// (a second derivative) is continuous along the profile, which a C1 scheme (Hermite,
// Akima) does not give; the price is that a noisy measured profile can overshoot between
// its points, which a smoothing step before this type would have to remove.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace wheelset::geometry {

// Thrown for a profile that cannot be used; what() is one line ("7 points, at least 10").
class ProfileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ProfileKind { Wheel, Rail };

class Profile {
 public:
  Profile() = default;
  // Checks the points (at least 10, all finite, y strictly increasing) and builds the
  // spline; throws ProfileError.
  Profile(ProfileKind kind, std::string name, std::vector<double> y, std::vector<double> z);

  ProfileKind kind() const noexcept { return kind_; }
  const std::string& name() const noexcept { return name_; }
  const std::vector<double>& y() const noexcept { return y_; }
  const std::vector<double>& z() const noexcept { return z_; }
  double y_min() const noexcept { return y_.front(); }
  double y_max() const noexcept { return y_.back(); }
  bool contains(double y) const noexcept { return y >= y_.front() && y <= y_.back(); }
  // A wheel's flange back (the y of its inner face, where the flange-back distance is
  // measured); a rail's is unused. Default: the smallest y of the points.
  double flange_back() const noexcept { return flange_back_; }
  void set_flange_back(double y) noexcept { flange_back_ = y; }

  // The interpolant, its slope dz/dy and second derivative at y (clamped to the range).
  double value(double y) const;
  double slope(double y) const;
  double second_derivative(double y) const;
  // All three at once: {z, dz/dy, d2z/dy2}.
  struct Point {
    double z, dz, d2z;
  };
  Point evaluate(double y) const;

 private:
  std::size_t segment(double y) const;
  ProfileKind kind_ = ProfileKind::Wheel;
  std::string name_;
  std::vector<double> y_, z_, m_;  // m_: second derivatives at the points
  double flange_back_ = 0.0;
};

// The profile rotated by `angle` [rad] in the (y, z) plane toward the track centre (the
// rail inclination, docs/model.md §26.2) and moved so that its highest point is y = 0, z = 0.
Profile inclined_rail(const Profile& rail, double angle);

// Parses an inclination text: "1:40", "1/40", "0"; returns the angle [rad]. Throws
// ProfileError naming the text.
double parse_inclination(const std::string& text);

}  // namespace wheelset::geometry
