#pragma once
// Scenarios whose runs end early, shared by the CLI's tests and run_to_timeseries's.

namespace wheelset::run_scenarios {

// Explicit Euler with h = 50 ms on the lateral spring-mass (omega = sqrt(2 s_y / m) =
// 84 rad/s, omega*h = 4.2): each step multiplies the amplitude by about 4, so the state
// overflows to inf/NaN within a few hundred steps. The derailment limit is set out of the
// way so that the blow-up itself is what gets detected.
inline constexpr const char* euler_blow_up = R"(
[run]
speed = "25 m/s"
duration = "100 s"
derail_limit = "1.7e308 m"
[initial]
y = "1 mm"
[integrator]
method = "euler"
dt = "50 ms"
[output]
interval = "50 ms"
)";

// 8 mm off centre and moving outwards at 1.5 m/s: beyond the 10 mm limit within 1 s.
inline constexpr const char* derailment = R"(
[run]
speed = "30 m/s"
duration = "1 s"
derail_limit = "10 mm"
[initial]
y = "8 mm"
ydot = "1.5 m/s"
)";

}  // namespace wheelset::run_scenarios
