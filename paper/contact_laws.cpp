// Part of stage 1 of the paper's study, beyond the paper: how much the answer hangs on the
// creep law. The linear critical speed and hunting frequency of the centred wheelset (e = 0)
// with each law of docs/model.md §13 on the paper's patch, and each law's creep curve over
// the lateral creepage (docs/contact.md). The paper's own law (Vermeulen-Johnson) is the
// first row: its numbers are those of the rest of the study.
#include <string>
#include <vector>

#include "paper/stages.hpp"
#include "wheelset/analysis/creep_curve.hpp"

namespace wheelset::paper {

namespace {

struct LawCase {
  const char* label;
  ContactSettings settings;
  PolachSet polach_set = PolachSet::dry;  // of settings.polach, for the patch calculator
};

std::vector<LawCase> law_cases() {
  auto law = [](CreepLaw l) {
    ContactSettings s;
    s.law = l;
    return s;
  };
  ContactSettings she_spin = law(CreepLaw::shen_hedrick_elkins);
  she_spin.spin = true;
  ContactSettings polach_wet = law(CreepLaw::polach);
  polach_wet.polach = polach_parameters(PolachSet::wet);  // the default settings carry the dry set
  ContactSettings fastsim = law(CreepLaw::fastsim);
  fastsim.fastsim_nx = fastsim.fastsim_ny = 20;
  return {{"Vermeulen-Johnson (the paper's)", law(CreepLaw::vermeulen_johnson)},
          {"Kalker linear", law(CreepLaw::kalker_linear)},
          {"Shen-Hedrick-Elkins", law(CreepLaw::shen_hedrick_elkins)},
          {"Shen-Hedrick-Elkins with spin", she_spin},
          {"Polach, dry", law(CreepLaw::polach)},
          {"Polach, wet", polach_wet, PolachSet::wet},
          {"FASTSIM 20 x 20", fastsim}};
}

}  // namespace

void contact_law_comparison(Context& c, LinearStage& r) {
  const std::vector<LawCase> cases = law_cases();
  json rows = json::array();
  r.laws.clear();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    c.progress(1, std::string("linear critical speed, creep law ") + cases[i].label, double(i) / double(cases.size()));
    Parameters p = c.p0;
    p.contact = cases[i].settings;
    LawResult law{cases[i].label, cases[i].settings, linear_critical_speed(p, vcr_scan_from, vcr_scan_to, vcr_scan_points, vcr_tolerance), {}};
    CreepPatchSpec spec;
    spec.law = p.contact.law;
    spec.polach_set = cases[i].polach_set;
    spec.a = p.a, spec.b = p.b, spec.N = p.N0, spec.mu = p.mu, spec.G = p.G, spec.nu = p.contact.poisson;
    spec.speed = paper_speed, spec.h1 = p.h1, spec.h2 = p.h2;
    spec.fastsim_nx = p.contact.fastsim_nx, spec.fastsim_ny = p.contact.fastsim_ny;
    const CreepPatch patch = make_creep_patch(spec);
    law.curve = creep_curve(patch, creep_point(patch, 0, 0, 0), {Creepage::xi_y, 0.0, creep_curve_xi_max, 121});
    rows.push_back({{"law", to_string(p.contact.law)},
                    {"label", law.label},
                    {"spin", p.contact.spin},
                    {"v_cr", law.lin.found ? json(law.lin.v_cr) : json(nullptr)},
                    {"hunting_frequency_hz", law.lin.found ? json(law.lin.frequency_hz) : json(nullptr)}});
    r.laws.push_back(std::move(law));
  }
  c.numbers["contact_laws"] = rows;
}

}  // namespace wheelset::paper
