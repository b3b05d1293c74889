// The one name table per enum (model/enum_names.hpp): every name reads back as its value,
// names are unique, and an unknown name is refused with the list of the known ones.

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "wheelset/analysis/creep_curve.hpp"
#include "wheelset/analysis/early_decision.hpp"
#include "wheelset/analysis/floquet.hpp"
#include "wheelset/sweeps/gpe_tolerance.hpp"
#include "wheelset/analysis/hopf_criticality.hpp"
#include "wheelset/analysis/lyapunov.hpp"
#include "wheelset/sweeps/map_class.hpp"
#include "wheelset/sweeps/monte_carlo.hpp"
#include "wheelset/analysis/simulation.hpp"
#include "wheelset/integrate/settings.hpp"
#include "wheelset/model/contact/contact_settings.hpp"
#include "wheelset/model/track/parameters.hpp"
#include "wheelset/results/poincare_csv.hpp"
#include "wheelset/wear/growth_analysis.hpp"
#include "wheelset/wear/segment_work.hpp"

using namespace wheelset;

namespace {

template <class E>
void expect_round_trip() {
  std::set<std::string> seen;
  for (const EnumName<E>& n : enum_names(E{})) {
    EXPECT_STREQ(to_string(n.value), n.name);
    EXPECT_EQ(parse<E>(n.name), n.value) << n.name;
    EXPECT_TRUE(seen.insert(n.name).second) << "name used twice: " << n.name;
  }
  EXPECT_FALSE(parse<E>("no such name").has_value());
}

}  // namespace

TEST(EnumNames, EveryNameReadsBackAsItsValue) {
  expect_round_trip<CreepLaw>();
  expect_round_trip<PolachSet>();
  expect_round_trip<PatchModel>();
  expect_round_trip<Method>();
  expect_round_trip<VerticalModel>();
  expect_round_trip<RunStatus>();
  expect_round_trip<EarlyClass>();
  expect_round_trip<sweeps::GpeDistribution>();
  expect_round_trip<sweeps::WorstCase>();
  expect_round_trip<Creepage>();
  expect_round_trip<sweeps::MapClass>();
  expect_round_trip<sweeps::LimitingCriterion>();
  expect_round_trip<HopfCriticality>();
  expect_round_trip<MotionType>();
  expect_round_trip<CycleBifurcation>();
  expect_round_trip<wear::GrowthModel>();
  expect_round_trip<wear::SimulationStatus>();
  expect_round_trip<results::SectionKind>();
}

TEST(EnumNames, TheNamesInFilesStayAsTheyWere) {
  EXPECT_STREQ(to_string(Method::DormandPrince), "dopri5");
  EXPECT_STREQ(to_string(RunStatus::StepUnderflow), "step_size_underflow");
  EXPECT_STREQ(to_string(sweeps::MapClass::not_computed), "");
  EXPECT_STREQ(to_string(sweeps::LimitingCriterion::yq), "YQ");
  EXPECT_STREQ(to_string(sweeps::LimitingCriterion::sum_y), "SumY");
  EXPECT_STREQ(to_string(sweeps::LimitingCriterion::none), "");
  EXPECT_STREQ(to_string(HopfCriticality::not_computed), "none");
  EXPECT_STREQ(to_string(HopfCriticality::undetermined), "");
  EXPECT_STREQ(to_string(MotionType::quasi_periodic), "quasi_periodic");
  EXPECT_STREQ(to_string(CycleBifurcation::none), "none");  // branch.csv's text
  EXPECT_STREQ(wear::to_string(wear::SimulationStatus::Ok), "completed");
  EXPECT_STREQ(to_string(results::SectionKind::YdotZero), "ydot0");
}

TEST(EnumNames, UnknownNamesAreRefusedWithTheKnownOnes) {
  CreepLaw law = CreepLaw::polach;
  EXPECT_FALSE(parse_creep_law("coulomb", law));
  EXPECT_EQ(law, CreepLaw::polach);  // unchanged
  try {
    sweeps::parse_worst_case("two_wheels");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown worst case 'two_wheels' (both_wheels, one_wheel)");
  }
  EXPECT_THROW(sweeps::parse_gpe_distribution("normal"), std::invalid_argument);
}
