// The variational trial's choice of target (lanes/variational_lanes.hpp): included once, from
// lane_step.cpp's HWY_ONCE part after chosen(), so that it runs on the target the other
// kernels run on (force_target included).

namespace wheelset::lanes {

namespace {

struct VariationalCode {
  std::int64_t target;
  void (*try_steps)(const LaneConstants&, VariationalLaneBatch&);
};

constexpr VariationalCode variational_code[] = {
#if HWY_TARGETS & HWY_AVX3
    {HWY_AVX3, N_AVX3::TryVariationalSteps},
#endif
#if HWY_TARGETS & HWY_AVX2
    {HWY_AVX2, N_AVX2::TryVariationalSteps},
#endif
#if HWY_TARGETS & HWY_SSE4
    {HWY_SSE4, N_SSE4::TryVariationalSteps},
#endif
#if HWY_TARGETS & HWY_SSSE3
    {HWY_SSSE3, N_SSSE3::TryVariationalSteps},
#endif
#if HWY_TARGETS & HWY_EMU128
    {HWY_EMU128, N_EMU128::TryVariationalSteps},
#endif
#if HWY_TARGETS & HWY_SCALAR
    {HWY_SCALAR, N_SCALAR::TryVariationalSteps},
#endif
};

}  // namespace

void try_variational_steps(const LaneConstants& c, VariationalLaneBatch& b) {
  const std::int64_t target = chosen().target;
  for (const VariationalCode& v : variational_code)
    if (v.target == target) return v.try_steps(c, b);
}

void set_variational_lane_step(VariationalLaneBatch& b, int lane, const double* z0, const double* k1, double t0,
                               double h, FlangeBranch branch, double delta) {
  b.t0[lane] = t0;
  b.h[lane] = h;
  for (int r = 0; r < n_variational_state; ++r) {
    b.x0[r][lane] = z0[r];
    b.k[1][r][lane] = k1[r];
  }
  b.flange_on[lane] = branch == FlangeBranch::Free ? 0.0 : 1.0;
  b.flange_offset[lane] = branch == FlangeBranch::Left ? delta : (branch == FlangeBranch::Right ? -delta : 0.0);
}

}  // namespace wheelset::lanes
