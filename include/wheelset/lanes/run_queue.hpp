#pragma once
// A queue of runs for the SIMD lanes that grows while the lanes run: a sweep whose next point
// depends on the last one (the tolerance's bisections, a point's realisations that stop at
// the first violation) adds runs once earlier ones have ended. The lanes number the runs in
// the order next() hands them out, from 0.

#include <cstddef>
#include <optional>

namespace wheelset::lanes {

template <class Job, class Result>
class RunQueue {
 public:
  virtual ~RunQueue() = default;
  // The next run to start; std::nullopt if none is ready now (a finished run may add more).
  // The job's model must outlive its run.
  virtual std::optional<Job> next() = 0;
  // Run `run` ended with `result` (the scalar path's result for its job, bit for bit).
  virtual void finished(std::size_t run, Result result) = 0;
};

}  // namespace wheelset::lanes
