#pragma once
// Model parameters of docs/model.md §2 (paper Table 1 with its corrections).
// Everything is SI: kg, m, s, N, rad. Speed is a property of the run, not of the
// wheelset, and lives in the scenario (see io/scenario.hpp).

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "wheelset/model/contact/contact_settings.hpp"
#include "wheelset/model/irregularity/track_irregularity.hpp"
#include "wheelset/model/track/parameters.hpp"
#include "wheelset/model/vehicle/parameters.hpp"

namespace wheelset {

class ContactTableLookup;  // model/contact_table_lookup.hpp

struct Parameters {
  double m_w = 511.0;        // mass of one wheel plus half axle [kg]; wheelset mass is 2*m_w
  double I = 678.0;          // yaw moment of inertia [kg m^2]
  double b0 = 0.716;         // half distance between the contact points [m]
  double d = 0.850;          // half lateral spacing of the primary suspension [m]
  double a = 6.578e-3;       // contact ellipse semi-axis, longitudinal [m]
  double b = 3.934e-3;       // contact ellipse semi-axis, lateral [m]
  double G = 8.08e10;        // shear modulus [N/m^2]
  double s_x = 1.823e6;      // longitudinal primary stiffness per axle box [N/m]
  double s_y = 3.646e6;      // lateral primary stiffness per axle box [N/m]
  double k_x = 2.0e3;        // longitudinal primary damping per axle box [N s/m]
  double k_y = 2.92e3;       // lateral primary damping per axle box [N s/m]
  double k0 = 14.6e6;        // flange contact stiffness [N/m]
  double delta = 9.1e-3;     // flange clearance [m]
  double mu = 0.15;          // friction coefficient [-]
  double N0 = 66.67e3;       // static normal load per wheel [N]
  double h1 = 0.54219;       // Vermeulen-Johnson coefficient, longitudinal [-]
  double h2 = 0.60252;       // Vermeulen-Johnson coefficient, lateral [-]
  double r0 = 0.4572;        // nominal rolling radius [m]
  double lambda = 0.05;      // conicity [-]
  // measured wheels: the constant rolling-radius difference Delta r0 = r_L - r_R of the
  // centred wheelset, r0 being their mean (docs/model.md §1.1) [m]; [parameters]
  // radius_difference, not in parameter_table()
  double radius_difference = 0.0;
  double e_L = 0.0;          // gravity point eccentricity of the left wheel [m]
  double e_R = 0.0;          // gravity point eccentricity of the right wheel [m]
  double beta = 0.0;         // phase of the right eccentric mass relative to the left [rad]
  double sigma_L = 0.0;      // wheel-fixed angle of the left eccentric mass [rad]; the right one sits at sigma_L + beta
  double rho = 7850.0;       // density of steel [kg/m^3]
  double k_w = 5.3e-9;       // wear coefficient: worn mass per frictional work [kg/J]
  double c = 13.156e-3;      // width of the worn band [m]
  int n_seg = 60;            // circumferential wear segments [-]
  ContactSettings contact;   // creep law, patch, spin (docs/model.md §14); not in parameter_table()
  VerticalParameters vertical;  // rigid or track vertical model (docs/model.md §17); not in parameter_table()
  IrregularitySettings irregularity;  // the track's irregularities, [track] (docs/model.md §28); not in parameter_table()
  VehicleParameters vehicle;  // wheelset, bogie or car, [model] vehicle, [bogie], [car] (docs/model.md §29); not in parameter_table()
  // the profiles' contact table (docs/model.md §27), built once where the scenario is read;
  // null: the paper's cone of conicity lambda with the flange of §6. Not in parameter_table()
  std::shared_ptr<const ContactTableLookup> contact_table;
};

// The lateral displacement at which the flange takes the contact [m]: delta on the cone
// (docs/model.md §6); on a contact table its own flange contact (45 deg, §27.4), or delta
// when the table has none. The safety outputs (the flange contact fraction) and the hunting
// start of the attractor test use it.
double flange_clearance(const Parameters& p) noexcept;

// How a parameter may be given by a user: its name, its physical dimension (for unit
// parsing) and the admissible range.
enum class Bound { Positive, NonNegative, Finite, IntegerAtLeast3 };

struct ParameterInfo {
  std::string_view name;
  std::string_view dimension;  // dimension name understood by io/units.hpp
  Bound bound;
  std::string_view meaning;
  double Parameters::*field;   // nullptr for n_seg (an int)
};

// The table of every parameter, in the order of docs/model.md §2.
const std::vector<ParameterInfo>& parameter_table();

// Reads/writes a parameter by name (n_seg is converted to/from double).
double get_parameter(const Parameters& p, std::string_view name);
void set_parameter(Parameters& p, std::string_view name, double value);

// Returns an empty string if the value is admissible for the parameter, otherwise the
// reason ("must be > 0"). Used by the scenario reader and by validate_values().
std::string check_parameter(const ParameterInfo& info, double value);

// Parameters are checked once, where they enter (a scenario file, a dict, an option):
// a reader checks each value as it reads it, then the rules between values. The Model and
// everything below trust what they are given. Each throws std::invalid_argument naming
// the first parameter (or "contact.<key>") that is out of range.
void validate_values(const Parameters& p);     // each value's own range, [vertical] included
void validate_relations(const Parameters& p);  // the rules between values (contact)
void validate(const Parameters& p);            // both: for parameters made in code

}  // namespace wheelset
