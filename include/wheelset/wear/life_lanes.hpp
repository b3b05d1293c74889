#pragma once
// The life map (wear/life_map.hpp, docs/model.md §19) with the wear steps of many points in
// SIMD lanes: each lane holds one point's wear run, and its current segment-work run
// (wear/segment_work_run.hpp) takes its trial steps in the lanes' kernel
// (lanes/work_lanes.hpp); the Newton start's monodromy and shooting (§23) and the profile
// update between steps stay scalar, per point (wear_loop.hpp's WearStepRun). A lane whose
// point ends takes the next one from a counter shared by the threads, so the points are
// life_map's bit for bit whatever the thread count and the order they end in.

#include <vector>

#include "wheelset/wear/life_map.hpp"

namespace wheelset::wear {

// True if base's life map can run in lanes: a single wheelset (not a bogie or a car) on
// the rigid vertical model and the ideal track, the paper's contact (Vermeulen-Johnson on the
// fixed patch, no spin), adaptive Dormand-Prince with the flange events located (the rule of
// lanes::lanes_apply, on round or worn wheels). Every other map takes the scalar path.
bool life_lanes_apply(const WearSpec& base);

// life_map(base, o, progress) in lanes, for a base that life_lanes_apply to.
std::vector<LifePoint> life_map_in_lanes(const WearSpec& base, const LifeMapOptions& o,
                                         const sweeps::PointProgress& progress = {});

}  // namespace wheelset::wear
