#pragma once
// The rigid contact table of a wheel and rail profile pair as the equations of motion read
// it (docs/model.md §27.2): the rolling radii and the contact angles of both wheels as
// functions of the lateral displacement y, interpolated by a monotone cubic Hermite spline
// on the table's uniform grid. C1 in y; a jump of the contact point (two-point contact,
// the flange) is a steep but continuous ramp over the one table step that holds it, without
// overshoot. Built once per scenario; at() allocates nothing and is the hot path.
// With the patch of each contact (docs/model.md §27.9) the lookup carries twelve more
// channels: each wheel's Hertz semi-axes at the table's load and Kalker's C11, C22, C23, C33
// at their a/b, so that the right-hand side evaluates no table of Kalker's.

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "wheelset/geometry/kalker_table.hpp"

namespace wheelset::geometry {
struct ContactTable;
}

namespace wheelset {

// The geometry of both wheels' contacts at one y (docs/model.md §27.1).
struct TableContact {
  double dr[2];         // rolling radius minus the centred wheelset's mean radius, r_j(y) - r_c [m]
  double tan_gamma[2];  // tangent of the contact angle (positive on tread and flange) [-]
  // the patch of each contact (docs/model.md §27.9), only when has_patch: the semi-axes along
  // and across the rolling direction at the table's load [m] and Kalker's coefficients at a/b
  bool has_patch = false;
  double a[2], b[2];
  geometry::KalkerCoefficients kalker[2];
};

class ContactTableLookup {
 public:
  // Channels of a node: dr_L, dr_R, tan_gamma_L, tan_gamma_R.
  static constexpr int n_channels = 4;
  using Values = std::array<double, n_channels>;
  // The patch's channels (docs/model.md §27.9): a_L, a_R, b_L, b_R, C11_L, C11_R, C22_L,
  // C22_R, C23_L, C23_R, C33_L, C33_R.
  static constexpr int n_patch_channels = 12;
  // the first eight of them: the semi-axes and the coefficients of the tangential creepages
  static constexpr int n_tangential_channels = 8;
  using PatchValues = std::array<double, n_patch_channels>;

  // From values on the uniform grid y_k = y_first + k step (at least 2 nodes, step > 0).
  // dr is taken as given (the caller subtracts the centred mean radius).
  ContactTableLookup(double y_first, double step, std::vector<Values> values);
  // The same with the patch's channels at the same nodes (all finite, a, b > 0).
  ContactTableLookup(double y_first, double step, std::vector<Values> values, std::vector<PatchValues> patch);
  // From the grid rows of a rigid contact table (docs/model.md §26.3); its located
  // two-point rows are left out (the jump is inside the grid step that holds it).
  // With patch_poisson (Poisson's ratio for Kalker's coefficients where the table has none)
  // and a table that has Hertz semi-axes, the lookup carries each contact's patch
  // (docs/model.md §27.9); without it, or when no grid row has finite a, b, it does not.
  // Throws std::invalid_argument on a table without a uniform grid.
  static ContactTableLookup from_table(const geometry::ContactTable& table,
                                       std::optional<double> patch_poisson = std::nullopt);

  // The contact geometry at y [m]; beyond the table's range the values continue linearly
  // with the end slopes (C1). With spin_coefficients false the patch's C23 and C33 are not
  // evaluated and are NaN: Vermeulen-Johnson's law reads a, b, C11, C22 alone (docs/model.md
  // §27.9), so it skips four of the sixteen cubics. Always inlined into its callers (among
  // them at(y_L, y_R), also always inlined), saving a call per lookup.
  [[gnu::always_inline]] TableContact at(double y, bool spin_coefficients = true) const noexcept {
    const double u = (y - y_first_) * inv_step_;
    const double last = static_cast<double>(nodes_.size() - 1);
    TableContact c;
    if (!(u > 0.0) || !(u < last)) [[unlikely]] {
      const bool low = !(u > 0.0);
      const Node& n = low ? nodes_.front() : nodes_.back();
      const double dy = low ? y - y_first_ : y - y_last_;
      c.dr[0] = n.v[0] + n.d[0] * dy, c.dr[1] = n.v[1] + n.d[1] * dy;
      c.tan_gamma[0] = n.v[2] + n.d[2] * dy, c.tan_gamma[1] = n.v[3] + n.d[3] * dy;
      // the patch is held at the end's values: a linear continuation could reach a <= 0
      if (has_patch_) set_patch(c, n.p, spin_coefficients);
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
    if (has_patch_) {
      // the same monotone cubic: between two nodes' values, so a, b stay > 0
      double q[n_patch_channels];
      for (int i = 0; i < n_tangential_channels; ++i)
        q[i] = h00 * a.p[i] + h01 * b.p[i] + (h10 * a.dp[i] + h11 * b.dp[i]);
      if (spin_coefficients)
        for (int i = n_tangential_channels; i < n_patch_channels; ++i)
          q[i] = h00 * a.p[i] + h01 * b.p[i] + (h10 * a.dp[i] + h11 * b.dp[i]);
      set_patch(c, q, spin_coefficients);
    }
    return c;
  }

  // Each wheel's contact geometry at its own displacement relative to its own rail [m]
  // (docs/model.md §28.5): the left wheel's columns at y_L, the right wheel's at y_R. With
  // y_L == y_R (the ideal track) it is at(y) itself, to the bit. Always inlined, as at(y):
  // the copies of the two lookups' halves and the channels a caller does not read then go.
  [[gnu::always_inline]] TableContact at(double y_L, double y_R, bool spin_coefficients = true) const noexcept {
    if (y_L == y_R) return at(y_L, spin_coefficients);
    const TableContact l = at(y_L, spin_coefficients), r = at(y_R, spin_coefficients);
    TableContact c;
    c.dr[0] = l.dr[0], c.tan_gamma[0] = l.tan_gamma[0];
    c.dr[1] = r.dr[1], c.tan_gamma[1] = r.tan_gamma[1];
    c.has_patch = l.has_patch;
    if (c.has_patch) {
      c.a[0] = l.a[0], c.b[0] = l.b[0], c.kalker[0] = l.kalker[0];
      c.a[1] = r.a[1], c.b[1] = r.b[1], c.kalker[1] = r.kalker[1];
    }
    return c;
  }

  // A node of the grid. The SIMD lanes' lookup (src/lanes/table_lane_step-inl.hpp) reads
  // the nodes and repeats at()'s operations on each lane's own interval.
  struct Node {
    double v[n_channels];  // values
    double d[n_channels];  // slopes d/dy
    double p[n_patch_channels];   // the patch's values (when has_patch_)
    double dp[n_patch_channels];  // their slopes d/dy
  };
  const Node* nodes() const noexcept { return nodes_.data(); }
  double inv_step() const noexcept { return inv_step_; }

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
  // whether the lookup carries each contact's patch (docs/model.md §27.9)
  bool has_patch() const noexcept { return has_patch_; }

 private:
  static void set_patch(TableContact& c, const double* q, bool spin_coefficients) noexcept {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    c.has_patch = true;
    for (int j = 0; j < 2; ++j) {
      c.a[j] = q[j], c.b[j] = q[2 + j];
      c.kalker[j] = {q[4 + j], q[6 + j], spin_coefficients ? q[8 + j] : nan, spin_coefficients ? q[10 + j] : nan};
    }
  }
  std::vector<Node> nodes_;
  double y_first_ = 0, y_last_ = 0, step_ = 0, inv_step_ = 0;
  double r_c_ = std::numeric_limits<double>::quiet_NaN();
  double flange_clearance_ = std::numeric_limits<double>::quiet_NaN();
  bool has_patch_ = false;
};

}  // namespace wheelset
