#pragma once
// The track model's constants (docs/model.md §17), folded once from the parameters: part
// of the Model (Model::track), so that every run, system and observer reads the same ones.

#include <cmath>

#include "wheelset/model/parameters.hpp"

namespace wheelset {

// Constants of the track model, folded once.
struct TrackConstants {
  VerticalParameters v;
  double N0 = 0, b0 = 0, d = 0;  // [N], [m], [m]
  double delta0 = 0;             // static Hertz compression (N0 / C_H)^(2/3) [m]
  double inv_mass = 0;           // 1 / (2 m_w) [1/kg]
  double inv_I_x = 0;            // [1/(kg m^2)]
  double inv_m_r = 0, inv_m_s = 0, inv_m_b = 0;  // [1/kg]
};

inline TrackConstants make_track_constants(const Parameters& p) {
  TrackConstants c;
  c.v = p.vertical;
  c.N0 = p.N0;
  c.b0 = p.b0;
  c.d = p.d;
  c.delta0 = std::cbrt((p.N0 / p.vertical.C_H) * (p.N0 / p.vertical.C_H));
  c.inv_mass = 1.0 / (2.0 * p.m_w);
  c.inv_I_x = 1.0 / p.vertical.I_x;
  c.inv_m_r = 1.0 / p.vertical.m_r;
  c.inv_m_s = 1.0 / p.vertical.m_s;
  c.inv_m_b = 1.0 / p.vertical.m_b;
  return c;
}

}  // namespace wheelset
