// libFuzzer target: the measured-profile CSV reader (wear/initial_profile.hpp) must refuse
// any bad file with a std::runtime_error naming it, never crash; an accepted profile must
// resample onto segments to finite radii deviations.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "wheelset/input/profile_text.hpp"
#include "wheelset/wear/initial_profile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = std::string(::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") + "/wheelset_fuzz_profile_" + std::to_string(::getpid()) + ".csv";
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    return 0;
  }
  try {
    const wheelset::MeasuredProfile p = wheelset::input::read_measured_profile(path);
    for (int n : {17, 60}) {
      for (double r : wheelset::wear::resample_onto_segments(p, n))
        if (!std::isfinite(r)) std::abort();  // an accepted profile must give finite radii
    }
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
