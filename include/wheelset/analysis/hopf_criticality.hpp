#pragma once
// The criticality of a Hopf bifurcation (docs/stability.md), with the names that the
// summaries and parameter_study.csv write.

#include <span>

#include "wheelset/model/enum_names.hpp"

namespace wheelset {

// Which way the cycle born at a Hopf point starts. not_computed: no continuation was run
// (a parameter study without --nonlinear, or no Hopf point); undetermined: the continuation
// found no two cycles to compare.
enum class HopfCriticality { not_computed, undetermined, subcritical, supercritical };

inline constexpr EnumName<HopfCriticality> hopf_criticality_names[] = {
    {HopfCriticality::not_computed, "none"},
    {HopfCriticality::undetermined, ""},
    {HopfCriticality::subcritical, "subcritical"},
    {HopfCriticality::supercritical, "supercritical"}};
constexpr std::span<const EnumName<HopfCriticality>> enum_names(HopfCriticality) noexcept {
  return hopf_criticality_names;
}

}  // namespace wheelset
