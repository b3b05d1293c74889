#pragma once
// The bisection in e of one GPE limit (docs/model.md §16.1, §29.10) as a sequence of points,
// so that the scalar path runs it in a loop and the SIMD lanes interleave the bisections of
// several searches (sweeps/point_searches_in_lanes.hpp): e = gpe_max first (admissible: the
// search ends there), then the midpoint of [lo, hi] until the bracket is no wider than the
// resolution. e = 0 is admissible (checked before the search).

#include <optional>

#include "wheelset/sweeps/stability_map.hpp"

namespace wheelset::sweeps {

struct BisectedLimit {
  double e_lim = 0.0;     // largest admissible e found [m]
  double next_gpe = 0.0;  // smallest inadmissible e found [m] (0: none up to gpe_max)
  LimitingCriterion limited_by = LimitingCriterion::none;  // at next_gpe, search_end if none
  int points = 0;         // points assessed
};

class GpeBisection {
 public:
  GpeBisection(double gpe_max, double resolution) : hi_(gpe_max), resolution_(resolution) {}

  // The eccentricity of the next point [m]; std::nullopt once the limit is found.
  std::optional<double> trial() const {
    if (done_) return std::nullopt;
    return limit_.points == 0 ? hi_ : 0.5 * (lo_ + hi_);
  }

  // The assessed point at trial().
  void record(const MapPoint& q) {
    const double e = *trial();
    if (limit_.points++ == 0 && q.admissible) {
      limit_.e_lim = e;
      limit_.limited_by = LimitingCriterion::search_end;
      done_ = true;
      return;
    }
    if (q.admissible) {
      lo_ = e;
    } else {
      hi_ = e;
      at_hi_ = limiting_criterion(q);
    }
    if (hi_ - lo_ > resolution_) return;
    done_ = true;
  }

  int points() const { return limit_.points; }

  // The limit once trial() is empty; before that (a stopped search), the bracket so far.
  BisectedLimit limit() const {
    if (limit_.limited_by == LimitingCriterion::search_end) return limit_;
    return BisectedLimit{lo_, hi_, at_hi_, limit_.points};
  }

 private:
  BisectedLimit limit_;
  double lo_ = 0.0, hi_, resolution_;
  LimitingCriterion at_hi_ = LimitingCriterion::none;
  bool done_ = false;
};

}  // namespace wheelset::sweeps
