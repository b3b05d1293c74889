#pragma once
// The rigid contact table of a wheel and rail profile pair as the equations of motion read
// it (docs/model.md §27.2): the rolling radii and the contact angles of both wheels as
// functions of the lateral displacement y, interpolated by a monotone cubic Hermite spline
// on the table's uniform grid. C1 in y; a jump of the contact point (two-point contact,
// the flange) is a steep but continuous ramp over the one table step that holds it, without
// overshoot. Built once per scenario; at() allocates nothing and is the hot path.

#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace wheelset::geometry {
struct ContactTable;
}

namespace wheelset {

// The geometry of both wheels' contacts at one y (docs/model.md §27.1).
struct TableContact {
  double dr[2];         // rolling radius minus the centred wheelset's mean radius, r_j(y) - r_c [m]
  double tan_gamma[2];  // tangent of the contact angle (positive on tread and flange) [-]
};

class ContactTableLookup {
 public:
  // Channels of a node: dr_L, dr_R, tan_gamma_L, tan_gamma_R.
  static constexpr int n_channels = 4;
  using Values = std::array<double, n_channels>;

  // From values on the uniform grid y_k = y_first + k step (at least 2 nodes, step > 0).
  // dr is taken as given (the caller subtracts the centred mean radius).
  ContactTableLookup(double y_first, double step, std::vector<Values> values);
  // From the grid rows of a rigid contact table (docs/model.md §26.3); its located
  // two-point rows are left out (the jump is inside the grid step that holds it).
  // Throws std::invalid_argument on a table without a uniform grid.
  static ContactTableLookup from_table(const geometry::ContactTable& table);

  // The contact geometry at y [m]; beyond the table's range the values continue linearly
  // with the end slopes (C1).
  TableContact at(double y) const noexcept {
    const double u = (y - y_first_) * inv_step_;
    const double last = static_cast<double>(nodes_.size() - 1);
    TableContact c;
    if (!(u > 0.0) || !(u < last)) [[unlikely]] {
      const bool low = !(u > 0.0);
      const Node& n = low ? nodes_.front() : nodes_.back();
      const double dy = low ? y - y_first_ : y - y_last_;
      c.dr[0] = n.v[0] + n.d[0] * dy, c.dr[1] = n.v[1] + n.d[1] * dy;
      c.tan_gamma[0] = n.v[2] + n.d[2] * dy, c.tan_gamma[1] = n.v[3] + n.d[3] * dy;
      return c;
    }
    const double k = std::floor(u);
    const double t = u - k;
    const Node& a = nodes_[static_cast<std::size_t>(k)];
    const Node& b = nodes_[static_cast<std::size_t>(k) + 1];
    // cubic Hermite basis on [0, 1]; the slopes are per step (d * step)
    const double s = 1.0 - t;
    const double h00 = (1.0 + 2.0 * t) * s * s, h01 = t * t * (3.0 - 2.0 * t);
    const double h10 = t * s * s * step_, h11 = -t * t * s * step_;
    double out[n_channels];
    for (int i = 0; i < n_channels; ++i) out[i] = h00 * a.v[i] + h01 * b.v[i] + (h10 * a.d[i] + h11 * b.d[i]);
    c.dr[0] = out[0], c.dr[1] = out[1], c.tan_gamma[0] = out[2], c.tan_gamma[1] = out[3];
    return c;
  }

  // Each wheel's contact geometry at its own displacement relative to its own rail [m]
  // (docs/model.md §28.5): the left wheel's columns at y_L, the right wheel's at y_R. With
  // y_L == y_R (the ideal track) it is at(y) itself, to the bit.
  TableContact at(double y_L, double y_R) const noexcept {
    if (y_L == y_R) return at(y_L);
    const TableContact l = at(y_L), r = at(y_R);
    TableContact c;
    c.dr[0] = l.dr[0], c.tan_gamma[0] = l.tan_gamma[0];
    c.dr[1] = r.dr[1], c.tan_gamma[1] = r.tan_gamma[1];
    return c;
  }

  double y_first() const noexcept { return y_first_; }
  double y_last() const noexcept { return y_last_; }
  double step() const noexcept { return step_; }
  std::size_t size() const noexcept { return nodes_.size(); }
  // the centred wheelset's mean rolling radius r_c that dr is taken from [m] (NaN when the
  // lookup was built from values)
  double centred_radius() const noexcept { return r_c_; }
  // the smallest |y| at which a wheel's contact angle exceeds 45 deg toward its flange
  // (the left wheel at y > 0, the right at y < 0): the table's flange clearance, which the
  // safety outputs and the hunting start take for the cone's delta (docs/model.md §27.4) [m];
  // NaN when the table has no flange contact (or the lookup was built from values)
  double flange_clearance() const noexcept { return flange_clearance_; }

 private:
  struct Node {
    double v[n_channels];  // values
    double d[n_channels];  // slopes d/dy
  };
  std::vector<Node> nodes_;
  double y_first_ = 0, y_last_ = 0, step_ = 0, inv_step_ = 0;
  double r_c_ = std::numeric_limits<double>::quiet_NaN();
  double flange_clearance_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace wheelset
