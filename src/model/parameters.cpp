#include "wheelset/model/parameters.hpp"

#include <cmath>
#include <stdexcept>

#include "wheelset/model/contact_table_lookup.hpp"

namespace wheelset {

const std::vector<ParameterInfo>& parameter_table() {
  using B = Bound;
  using P = Parameters;
  static const std::vector<ParameterInfo> table = {
      {"m_w", "mass", B::Positive, "mass of one wheel plus half axle", &P::m_w},
      {"I", "moment_of_inertia", B::Positive, "yaw moment of inertia", &P::I},
      {"b0", "length", B::Positive, "half distance between the contact points", &P::b0},
      {"d", "length", B::Positive, "half lateral spacing of the primary suspension", &P::d},
      {"a", "length", B::Positive, "contact ellipse semi-axis (longitudinal)", &P::a},
      {"b", "length", B::Positive, "contact ellipse semi-axis (lateral)", &P::b},
      {"G", "pressure", B::Positive, "shear modulus", &P::G},
      {"s_x", "stiffness", B::Positive, "longitudinal primary stiffness per axle box", &P::s_x},
      {"s_y", "stiffness", B::Positive, "lateral primary stiffness per axle box", &P::s_y},
      {"k_x", "damping", B::NonNegative, "longitudinal primary damping per axle box", &P::k_x},
      {"k_y", "damping", B::NonNegative, "lateral primary damping per axle box", &P::k_y},
      {"k0", "stiffness", B::Positive, "flange contact stiffness", &P::k0},
      {"delta", "length", B::Positive, "flange clearance", &P::delta},
      {"mu", "dimensionless", B::Positive, "friction coefficient", &P::mu},
      {"N0", "force", B::Positive, "static normal load per wheel", &P::N0},
      {"h1", "dimensionless", B::Positive, "Vermeulen-Johnson coefficient (longitudinal)", &P::h1},
      {"h2", "dimensionless", B::Positive, "Vermeulen-Johnson coefficient (lateral)", &P::h2},
      {"r0", "length", B::Positive, "nominal rolling radius", &P::r0},
      {"lambda", "dimensionless", B::NonNegative, "conicity", &P::lambda},
      {"e_L", "length", B::NonNegative, "gravity point eccentricity, left wheel", &P::e_L},
      {"e_R", "length", B::NonNegative, "gravity point eccentricity, right wheel", &P::e_R},
      {"beta", "angle", B::Finite, "phase of the right eccentricity relative to the left", &P::beta},
      {"sigma_L", "angle", B::Finite, "wheel-fixed angle of the left eccentric mass", &P::sigma_L},
      {"rho", "density", B::Positive, "density of steel", &P::rho},
      {"k_w", "wear_coefficient", B::Positive, "worn mass per frictional work", &P::k_w},
      {"c", "length", B::Positive, "width of the worn band", &P::c},
      {"n_seg", "count", B::IntegerAtLeast3, "circumferential wear segments", nullptr},
  };
  return table;
}

static const ParameterInfo& find_info(std::string_view name) {
  for (const auto& info : parameter_table())
    if (info.name == name) return info;
  throw std::invalid_argument("unknown parameter '" + std::string(name) + "'");
}

double get_parameter(const Parameters& p, std::string_view name) {
  const auto& info = find_info(name);
  if (info.field == nullptr) return static_cast<double>(p.n_seg);
  return p.*(info.field);
}

void set_parameter(Parameters& p, std::string_view name, double value) {
  const auto& info = find_info(name);
  if (info.field == nullptr)
    p.n_seg = static_cast<int>(std::lround(value));
  else
    p.*(info.field) = value;
}

std::string check_parameter(const ParameterInfo& info, double value) {
  if (!std::isfinite(value)) return "must be a finite number";
  switch (info.bound) {
    case Bound::Positive:
      if (!(value > 0.0)) return "must be > 0";
      break;
    case Bound::NonNegative:
      if (value < 0.0) return "must be >= 0";
      break;
    case Bound::Finite:
      break;
    case Bound::IntegerAtLeast3:
      if (value != std::floor(value)) return "must be a whole number";
      if (value < 3.0) return "must be >= 3";
      if (value > 100000.0) return "must be <= 100000";
      break;
  }
  return {};
}

void validate_values(const Parameters& p) {
  for (const auto& info : parameter_table()) {
    const std::string why = check_parameter(info, get_parameter(p, info.name));
    if (!why.empty())
      throw std::invalid_argument("parameter '" + std::string(info.name) + "' " + why);
  }
  const ContactProblem c = check_contact_values(p.contact);
  if (!c.key.empty()) throw std::invalid_argument("contact." + c.key + " " + c.reason);
  validate(p.vertical);
}

void validate_relations(const Parameters& p) {
  // both measured radii r0 +- radius_difference / 2 must be positive (docs/model.md §1.1)
  if (!(std::abs(p.radius_difference) < 2.0 * p.r0))
    throw std::invalid_argument("parameter 'radius_difference' must be smaller in magnitude than 2 r0 (both radii "
                                "r0 +- radius_difference / 2 above 0)");
  const ContactProblem c = check_contact_relations(p.contact, p.a / p.b);
  if (!c.key.empty()) throw std::invalid_argument("contact." + c.key + " " + c.reason);
}

void validate(const Parameters& p) {
  validate_values(p);
  validate_relations(p);
}

}  // namespace wheelset

namespace wheelset {

double flange_clearance(const Parameters& p) noexcept {
  if (p.contact_table && std::isfinite(p.contact_table->flange_clearance())) return p.contact_table->flange_clearance();
  return p.delta;
}

}  // namespace wheelset
