// S1002 and UIC60 (docs/model.md §26.1).
#include "wheelset/geometry/builtin_profiles.hpp"

#include <algorithm>
#include <cmath>

namespace wheelset::geometry {

double s1002_height(double y_m) {
  // H. Netter's sections A-H of S1002, y and the result in mm; bounds from the field side
  // (A) to the flange back (H). Coefficients as published with the DLR form (docs/model.md §26.1).
  const double s = y_m * 1e3;
  auto circle = [](double a, double b, double c, double sgn, double x) {
    const double q = b * b - (x + c) * (x + c);
    return a + sgn * std::sqrt(std::max(q, 0.0));
  };
  double f;
  if (s >= 32.15796) {  // A
    f = 1.364323640 - 0.066666667 * s;
  } else if (s >= -26.0) {  // B
    const double c[] = {0.0,           -3.358537058e-02, 1.565681624e-03, -2.810427944e-05, 5.844240864e-08,
                        -1.562379023e-08, 5.309217349e-15, -5.957839843e-12, 2.646656573e-13};
    f = 0.0;
    for (int i = 8; i >= 0; --i) f = f * s + c[i];
  } else if (s >= -35.0) {  // C
    const double c[] = {-4.320221063e+03, -1.038384026e+03, -1.065501873e+02, -6.051367875,
                        -2.054332446e-01, -4.169739389e-03, -4.687195829e-05, -2.252755540e-07};
    f = 0.0;
    for (int i = 7; i >= 0; --i) f = f * s + c[i];
  } else if (s >= -38.426669071) {  // D
    f = circle(16.446, 13.0, 26.210665, -1.0, s);
  } else if (s >= -39.764473993) {  // E
    f = -93.576667419 - 2.747477419 * s;
  } else if (s >= -49.662510381) {  // F
    f = circle(8.834924130, 20.0, 58.558326413, 1.0, s);
  } else if (s >= -62.764705882) {  // G
    f = circle(16.0, 12.0, 55.0, 1.0, s);
  } else {  // H
    f = circle(9.519259302, 20.5, 49.5, 1.0, s);
  }
  return f * 1e-3;
}

Profile s1002() {
  std::vector<double> y, z;
  for (int i = -690; i <= 600; ++i) {
    const double yi = i * 1e-4;
    y.push_back(yi);
    z.push_back(s1002_height(yi));
  }
  Profile p(ProfileKind::Wheel, "S1002", std::move(y), std::move(z));
  p.set_flange_back(-0.070);
  return p;
}

Profile uic60() {
  // in mm, z up, crown at (0, 0); the field half built, the gauge half mirrored
  const double R1 = 300, R2 = 80, R3 = 13, t1 = 10.5, half_width = 36.0, flank = 1.0 / 20, depth = 20.0;
  const double beta = std::atan(flank);
  // R300 centre, the R80 centre on the line through the tangent point t1
  const double c1y = 0, c1z = -R1;
  const double e1y = t1 / R1, e1z = std::sqrt(1 - e1y * e1y);
  const double c2y = c1y + (R1 - R2) * e1y, c2z = c1z + (R1 - R2) * e1z;
  // R13 centre: its tangent point with the flank at the half width, inside the R80 arc
  const double c3y = half_width - R3 * std::cos(beta);
  const double c3z = c2z + std::sqrt((R2 - R3) * (R2 - R3) - (c3y - c2y) * (c3y - c2y));
  struct P {
    double y, z;
  };
  std::vector<P> half;
  auto arc = [&](double cy, double cz, double r, double a0, double a1, int n) {
    // angle from the upward vertical, toward the field
    for (int i = 0; i < n; ++i) {
      const double a = a0 + (a1 - a0) * i / n;
      half.push_back({cy + r * std::sin(a), cz + r * std::cos(a)});
    }
  };
  const double a1 = std::asin(e1y);
  const double a2 = std::atan2(c3y - c2y, c3z - c2z);
  const double a3 = M_PI / 2 - beta;  // the R13 arc ends where its normal is the flank's
  arc(c1y, c1z, R1, 0.0, a1, 60);
  arc(c2y, c2z, R2, a1, a2, 160);
  arc(c3y, c3z, R3, a2, a3, 200);
  const double ty = c3y + R3 * std::sin(a3), tz = c3z + R3 * std::cos(a3);
  for (int i = 0; i <= 40; ++i) {
    const double z = tz - (depth + tz) * i / 40;
    half.push_back({ty + (tz - z) * flank, z});
  }
  std::vector<double> y, z;
  for (auto it = half.rbegin(); it != half.rend(); ++it)
    if (it->y > 0) y.push_back(-it->y * 1e-3), z.push_back(it->z * 1e-3);
  for (const auto& p : half) y.push_back(p.y * 1e-3), z.push_back(p.z * 1e-3);
  return Profile(ProfileKind::Rail, "UIC60", std::move(y), std::move(z));
}

Profile builtin_profile(const std::string& name, ProfileKind kind) {
  if (kind == ProfileKind::Wheel && name == "S1002") return s1002();
  if (kind == ProfileKind::Rail && (name == "UIC60" || name == "60E1")) return uic60();
  std::string known;
  for (const auto& n : builtin_profile_names(kind)) known += (known.empty() ? "" : ", ") + n;
  throw ProfileError("unknown built-in " + std::string(kind == ProfileKind::Wheel ? "wheel" : "rail") +
                     " profile '" + name + "' (built-in: " + known + "; or a file)");
}

std::vector<std::string> builtin_profile_names(ProfileKind kind) {
  if (kind == ProfileKind::Wheel) return {"S1002"};
  return {"UIC60", "60E1"};
}

}  // namespace wheelset::geometry
