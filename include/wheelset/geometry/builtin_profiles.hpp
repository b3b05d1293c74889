#pragma once
// The built-in profiles (docs/model.md §26.1): the wheel S1002 and the rail UIC60 (60E1).

#include <string>
#include <vector>

#include "wheelset/geometry/profile.hpp"

namespace wheelset::geometry {

// S1002 (EN 13715) in the analytic eight-section form of H. Netter (DLR), the form the
// Manchester contact benchmark's wheel file reproduces; sampled every 0.1 mm over
// y = -69 ... 60 mm from the tape circle (the flange back at -70 mm is vertical and is left
// out; flange_back() is -70 mm).
Profile s1002();
// The S1002 formula itself at y [m] (-0.070 ... 0.060): radius above r0 [m].
double s1002_height(double y);

// UIC60 / 60E1 head, not inclined: crown arc R300 to |y| = 10.5 mm, R80, R13 and the 1:20
// flank, arcs tangent to each other, the R13 arc meeting the flank at the half head width
// 36 mm; down to 20 mm below the crown.
Profile uic60();

// "S1002" (a wheel) or "UIC60" / "60E1" (a rail); throws ProfileError for another name.
Profile builtin_profile(const std::string& name, ProfileKind kind);
// The names builtin_profile knows for `kind`.
std::vector<std::string> builtin_profile_names(ProfileKind kind);

}  // namespace wheelset::geometry
