#pragma once
// What one time-domain run of the wheelset needs: the model parameters, the forward
// speed, the initial state, how long, how to integrate and how often to sample. The
// configuration layer's Scenario is a RunSpec with a name and the wear settings.

#include "wheelset/integrate/settings.hpp"
#include "wheelset/model/parameters.hpp"
#include "wheelset/model/state.hpp"

namespace wheelset {

struct RunSpec {
  Parameters parameters;
  double speed = 25.0;          // forward speed v [m/s]
  double duration = 5.0;        // simulated time [s]
  double derail_limit = 0.030;  // |y| beyond which the run stops as derailed [m]
  State initial = State::Zero();
  IntegratorSettings integrator;
  double output_interval = 1e-3;  // time between output samples [s]
};

}  // namespace wheelset
