#pragma once
// contact_table.csv, the rigid contact table as a file (docs/model.md §26.3, §27.8): written
// by `wheelset geometry`, read back by its figures and, as [geometry] table, by the
// equations of motion, so that a table from another tool (GENSYS, CONTACT, DYTSI) converted
// to these columns runs as is. One row per lateral displacement, SI (m, rad):
//   y, delta_r, roll, z, then per wheel (suffix _L, _R): r, gamma, ycp_rail, ycp_wheel,
//   a, b (the Hertz semi-axes under the wheel load, nan where not Hertzian), C11, C22, C23,
//   C33 (Kalker's coefficients at a/b, nan where a, b are or outside his table), n_contacts,
//   and the second point of a two-point contact (suffix _2 after the wheel's: r_L_2, ...;
//   nan where there is none).

#include <string>

#include "wheelset/geometry/contact_table.hpp"

namespace wheelset::geometry {

void write_contact_table_csv(const std::string& path, const ContactTable& table);

// The rows (the table's jumps are the rows with a second point). Only y, r_L, gamma_L,
// r_R, gamma_R are required: what the equations of motion read (docs/model.md §27.2).
// A missing delta_r is r_L - r_R; a missing roll, z, ycp, a, b or C_ij column is NaN in every
// row; a missing n_contacts column means one point per wheel. Throws ProfileError
// "<path>: ..." naming the missing columns, or "<path>:<line>: column '<name>': ..." for a
// value that is not a number, not finite where required (y, r, gamma), a radius <= 0, a
// contact angle outside (-90, 90) deg, or a y not above the row before.
ContactTable read_contact_table_csv(const std::string& path);

}  // namespace wheelset::geometry
