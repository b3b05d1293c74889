#pragma once
// Profiles from files (docs/model.md §26.1): CSV with columns y, z (SI, or units in the
// header: "y [mm], z [mm]") in this layer's conventions (profile.hpp), and SIMPACK
// .prw (wheel) / .prr (rail) files, whose y and z point down and which carry mirror and
// unit flags.

#include <string>

#include "wheelset/geometry/profile.hpp"

namespace wheelset::geometry {

// Reads a CSV profile; throws ProfileError "<path>: line N: reason" (or "<path>: reason").
Profile read_profile_csv(const std::string& path, ProfileKind kind);
// Reads a SIMPACK profile (.prw, .prr); throws ProfileError naming the path.
Profile read_simpack_profile(const std::string& path, ProfileKind kind);
// Reads a MiniProf rail profile (.ban: X toward the track centre, Y down, mm); a wheel
// .ban is refused (its axes are unchecked). Throws ProfileError naming the path.
Profile read_miniprof_profile(const std::string& path, ProfileKind kind);
// A built-in name (builtin_profiles.hpp) or a file (by its extension: .prw, .prr as
// SIMPACK, .ban as MiniProf, anything else as CSV); a relative path is taken from `base_dir` when that is
// not empty. Throws ProfileError.
Profile load_profile(const std::string& name_or_path, ProfileKind kind, const std::string& base_dir = "");

}  // namespace wheelset::geometry
