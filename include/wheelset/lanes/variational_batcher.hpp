#pragma once
// The continuation's flow maps (analysis/continuation.hpp: flow_with_sensitivity of the
// variational equations, docs/model.md §10) of several threads in the SIMD lanes
// (lanes/variational_lanes.hpp). Each caller of flow() blocks while its run waits in a queue;
// `drivers` threads of the batcher take the queued runs into their lanes, refilling a lane as
// its run ends, and wake each run's caller with its result. Each run is the scalar path's
// AdaptiveRun on VariationalSystem with its trial steps computed in a lane (accept/reject and
// the flange events stay the run's own, lanes/lane_loop.hpp), so flow() returns
// flow_with_sensitivity's result bit for bit however the runs were grouped, whatever the
// threads and their timing: a parameter study's file is the scalar path's (docs/stability.md).

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "wheelset/analysis/variational.hpp"

namespace wheelset::lanes {

// The variational lanes pay only on vectors of this many doubles or more (vector_lanes():
// AVX2 and AVX-512); on the 2-wide targets and Highway's scalar one a trial step of the lanes
// costs more than the scalar path's (docs/performance.md, "SIMD lanes").
inline constexpr int variational_lanes_min_width = 4;

// True if flow_with_sensitivity(m, x0, t0, duration, o, with_speed) can run in the lanes: the
// paper's contact on the fixed patch (no spin, no contact table, not the general contact
// models) on round wheels, the rigid vertical model on the ideal track, adaptive
// Dormand-Prince with the flange events located, with s = dx/dv (the continuation's runs), on
// a target of variational_lanes_min_width doubles or more. Every other run takes the scalar
// path (the batcher runs it on the caller's thread).
bool variational_lanes_apply(const Model& m, const IntegratorSettings& o, bool with_speed);

class VariationalBatcher final : public FlowSource {
 public:
  // `drivers` threads (at least 1), each with lanes::max_lanes lanes.
  explicit VariationalBatcher(int drivers);
  // Waits for the runs in flight; call once no thread calls flow() any more.
  ~VariationalBatcher() override;
  VariationalBatcher(const VariationalBatcher&) = delete;
  VariationalBatcher& operator=(const VariationalBatcher&) = delete;

  // flow_with_sensitivity(m, x0, t0, duration, o, with_speed), in a lane if
  // variational_lanes_apply, else on this thread. m must outlive the call (it does: the call
  // blocks). Rethrows what a driver threw while it held this run.
  FlowSensitivity flow(const Model& m, const State& x0, double t0, double duration, const IntegratorSettings& o,
                       bool with_speed) override;

  struct Request;  // a queued run and where its caller waits

 private:
  void drive();
  std::mutex mtx_;
  std::condition_variable queued_;  // a run was queued, or the batcher closes
  std::deque<Request*> pending_;
  bool closing_ = false;
  std::vector<std::thread> drivers_;
  friend class RequestQueue;
};

}  // namespace wheelset::lanes
