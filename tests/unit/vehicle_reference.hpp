#pragma once
// The independent SciPy reference of the bogie and the car (tests/reference/vehicle_ref.py,
// docs/model.md §29.7, §29.16): its input from the C++ parameters, and one call of it.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "wheelset/model/parameters.hpp"
#include "wheelset/model/track/parameters.hpp"
#include "wheelset/model/vehicle/parameters.hpp"
#include "command_output.hpp"
#include "wheelset_test_paths.hpp"

namespace wheelset::test {

// Runs tests/reference/vehicle_ref.py with `in` on stdin.
inline nlohmann::json vehicle_reference(const nlohmann::json& in) {
  const std::string cmd = "echo '" + in.dump() + "' | /usr/bin/python3 " WHEELSET_SOURCE_DIR
                          "/tests/reference/vehicle_ref.py";
  return nlohmann::json::parse(command_output(cmd), nullptr, false);
}

// The reference's input for a vehicle (its key names are docs/model.md §2 and §29.4's).
inline nlohmann::json reference_input(const Parameters& p, const VehicleParameters& vp, double v) {
  nlohmann::json w;
  for (const ParameterInfo& info : parameter_table())
    if (info.field != nullptr) w[std::string(info.name)] = p.*info.field;
  const BogieParameters& b = vp.bogie;
  const CarParameters& c = vp.car;
  nlohmann::json gpe = nlohmann::json::array({{p.e_L, p.e_R, p.beta, p.sigma_L}});
  for (int i = 1; i < wheelset_count(vp.vehicle); ++i) {
    const WheelsetGpe& g = vp.other_wheelsets[std::size_t(i - 1)];
    gpe.push_back({g.e_L, g.e_R, g.beta, g.sigma_L});
  }
  return {{"vehicle", vp.vehicle == Vehicle::car ? "car" : "bogie"},
          {"wheelset", w},
          {"bogie", {{"m_f", b.m_f}, {"I_fz", b.I_fz}, {"I_fx", b.I_fx}, {"a_b", b.a_b}, {"h_p", b.h_p},
                     {"s_z", b.s_z}, {"k_z", b.k_z}, {"k_sy", b.k_sy}, {"c_sy", b.c_sy}, {"h_fs", b.h_fs},
                     {"k_sz", b.k_sz}, {"c_sz", b.c_sz}, {"d_s", b.d_s}, {"k_spsi", b.k_spsi}, {"c_spsi", b.c_spsi}}},
          {"car", {{"m_c", c.m_c}, {"I_cz", c.I_cz}, {"I_cx", c.I_cx}, {"l_c", c.l_c}, {"h_cs", c.h_cs}}},
          {"gpe", gpe},
          {"v", v}};
}

// The [vertical] keys of p (docs/model.md §17.3), for the reference's track model.
inline nlohmann::json vertical_reference_input(const Parameters& p) {
  nlohmann::json v;
  for (const VerticalKeyInfo& info : vertical_key_table()) v[std::string(info.name)] = p.vertical.*info.field;
  return v;
}

// Runs the reference's trajectory from x0 (`in` as reference_input gives it) at `times` and
// compares ours, sampled there, to 1e-6 of each component's largest value (both integrate to
// rtol 1e-12; 1e-6 is the reference comparisons' tolerance, tests/reference/README.md); a
// component that stays 0 is skipped. Returns the largest relative error.
template <class Vec>
double compare_trajectory_with_reference(nlohmann::json in, const Vec& x0, const std::vector<double>& times,
                                         const std::vector<Vec>& ours) {
  in["command"] = "trajectory";
  in["x0"] = std::vector<double>(x0.data(), x0.data() + x0.size());
  in["times"] = times;
  const nlohmann::json out = vehicle_reference(in);
  if (!out.contains("states")) {
    ADD_FAILURE() << out.dump();
    return 1.0;
  }
  Vec scale = Vec::Zero();
  for (const Vec& x : ours) scale = scale.cwiseMax(x.cwiseAbs());
  double worst = 0.0;
  for (std::size_t k = 0; k < times.size(); ++k)
    for (int c = 0; c < Vec::RowsAtCompileTime; ++c) {
      if (scale[c] == 0.0) continue;
      const double err = std::abs(ours[k][c] - out["states"][k][std::size_t(c)].template get<double>()) / scale[c];
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-6) << "t=" << times[k] << " component " << c;
    }
  return worst;
}

}  // namespace wheelset::test
