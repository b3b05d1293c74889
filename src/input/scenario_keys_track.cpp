// The rows of the scenario schema for [track]: the track's irregularities (docs/scenario.md,
// docs/model.md §28), and the rules between them that ScenarioBuilder::finish applies.
#include <algorithm>
#include <filesystem>

#include "scenario_keys.hpp"

namespace wheelset::input {

namespace {

// The section is written only for an irregular track, so that the ideal track's files stay
// as they were.
bool irregular(const Scenario& s) { return s.parameters.irregularity.active(); }
// The sinusoid's keys are written for the sinusoid only.
bool sinusoidal(const Scenario& s) { return s.parameters.irregularity.spectrum == IrregularitySpectrum::sinusoid; }

IrregularitySettings& settings(Scenario& s) { return s.parameters.irregularity; }
const IrregularitySettings& settings(const Scenario& s) { return s.parameters.irregularity; }

template <class Ref>
ScenarioKey track_length_key(std::string name, Rule rule, std::string meaning, Ref ref) {
  ScenarioKey k = quantity_key("track", std::move(name), "length", std::move(rule), std::move(meaning), ref);
  k.written = irregular;
  return k;
}

}  // namespace

std::vector<ScenarioKey> track_keys() {
  std::vector<ScenarioKey> keys;
  std::vector<std::string> names;
  for (const EnumName<IrregularitySpectrum>& n : irregularity_spectrum_names) names.emplace_back(n.name);
  ScenarioKey spectrum = choice_key(
      "track", "irregularity", names,
      "the track's irregularities: `none` (ideal track), the ERRI B176 spectra at low or high level, "
      "a measured track (`file`), one sinusoid per component (`sinusoid`) or the FRA track classes 1 to 6 "
      "(`fra1` ... `fra6`); docs/model.md §28",
      [](Scenario& s, const std::string& v) { return parse(v, settings(s).spectrum); },
      [](const Scenario& s) { return std::string(to_string(settings(s).spectrum)); });
  spectrum.written = irregular;
  keys.push_back(std::move(spectrum));

  ScenarioKey file{"track", "file", KeyType::Text, "", "a CSV file",
                   "irregularity = \"file\": the measured track (columns s, alignment, level, cross_level, gauge; "
                   "SI or units in brackets), relative to the scenario file",
                   {}, {}, {}, {}, true};
  file.set = [](Scenario& s, const KeyValue& v) {
    const std::string& text = std::get<std::string>(v);
    if (text.empty()) throw std::invalid_argument("must name a file");
    settings(s).file = text;
  };
  file.get = [](const Scenario& s) -> std::optional<KeyValue> {
    if (settings(s).file.empty()) return std::nullopt;
    return KeyValue(settings(s).file);
  };
  file.written = irregular;
  keys.push_back(std::move(file));

  ScenarioKey seed = integer_key("track", "seed", at_least(0), "seed of the realisations' counter-based stream",
                                 [](auto& s) -> auto& { return s.parameters.irregularity.seed; });
  seed.written = irregular;
  keys.push_back(std::move(seed));
  ScenarioKey realisation =
      integer_key("track", "realisation", at_least(0),
                  "which realisation of (irregularity, seed): 0, 1, ...; in a sweep with --track-realisations N "
                  "the first of r .. r+N-1 (docs/model.md §28.8)",
                  [](auto& s) -> auto& { return s.parameters.irregularity.realisation; });
  realisation.written = irregular;
  keys.push_back(std::move(realisation));
  keys.push_back(track_length_key("wavelength_min", positive(), "shortest wavelength of the realisation; < wavelength_max",
                                  [](auto& s) -> auto& { return s.parameters.irregularity.wavelength_min; }));
  keys.push_back(track_length_key("wavelength_max", positive(), "longest wavelength of the realisation",
                                  [](auto& s) -> auto& { return s.parameters.irregularity.wavelength_max; }));
  ScenarioKey scale = quantity_key("track", "scale", "dimensionless", non_negative(), "factor on the amplitudes",
                                   [](auto& s) -> auto& { return s.parameters.irregularity.scale; });
  scale.written = irregular;
  keys.push_back(std::move(scale));
  ScenarioKey length = track_length_key("length", positive(),
                                        "period of a generated realisation; default: the run's distance speed * "
                                        "duration (map, tolerance: top speed * (settle + window)), at least "
                                        "wavelength_max",
                                        [](auto& s) -> auto& { return s.parameters.irregularity.length; });
  // 0 until finish_track() resolves the default: no value of its own yet
  length.get = [](const Scenario& s) -> std::optional<KeyValue> {
    if (settings(s).length == 0.0) return std::nullopt;
    return KeyValue(settings(s).length);
  };
  keys.push_back(std::move(length));

  // docs/model.md §28.7: component c = amplitude_c sin(2 pi s / wavelength)
  for (int c = 0; c < irregularity_components; ++c) {
    const std::string component(irregularity_component_names[c]);
    ScenarioKey amplitude = quantity_key(
        "track", component + "_amplitude", "length", finite(),
        "irregularity = \"sinusoid\": amplitude of the " + component + " (docs/model.md §28.7)",
        [c](auto& s) -> auto& { return s.parameters.irregularity.amplitude[static_cast<std::size_t>(c)]; });
    amplitude.written = sinusoidal;
    keys.push_back(std::move(amplitude));
  }
  ScenarioKey wavelength = quantity_key("track", "wavelength", "length", positive(),
                                        "irregularity = \"sinusoid\": the sinusoids' wavelength",
                                        [](auto& s) -> auto& { return s.parameters.irregularity.wavelength; });
  // no value of its own until set: a sinusoid needs one
  wavelength.get = [](const Scenario& s) -> std::optional<KeyValue> {
    if (settings(s).wavelength == 0.0) return std::nullopt;
    return KeyValue(settings(s).wavelength);
  };
  wavelength.written = sinusoidal;
  keys.push_back(std::move(wavelength));
  return keys;
}

void finish_track(Scenario& s, bool read_files) {
  IrregularitySettings& t = settings(s);
  if (!t.active()) return;
  auto fail = [&s](const std::string& key, const std::string& why) {
    throw ScenarioError(s.source + ": track." + key + ": " + why);
  };
  if (!(t.wavelength_min < t.wavelength_max)) fail("wavelength_min", "must be < track.wavelength_max");
  if (t.spectrum == IrregularitySpectrum::file) {
    if (t.file.empty()) fail("file", "irregularity = \"file\" needs track.file");
    if (read_files) {
      std::filesystem::path path(t.file);
      if (!path.is_absolute()) path = std::filesystem::path(s.source).parent_path() / path;
      try {
        t.measured = read_measured_track(path.string());
      } catch (const std::exception& e) {
        fail("file", e.what());
      }
    }
  } else if (t.spectrum == IrregularitySpectrum::sinusoid) {
    // the sinusoid's period is its wavelength (docs/model.md §28.7)
    if (!(t.wavelength > 0.0)) fail("wavelength", "irregularity = \"sinusoid\" needs track.wavelength");
    return;
  } else if (s.keys_set.count("track.length") == 0) {
    // docs/model.md §28.3: the realisation does not repeat within the run
    t.length = std::max(s.speed * s.duration, t.wavelength_max);
  }
  if (t.spectrum != IrregularitySpectrum::file && !(t.length >= t.wavelength_max))
    fail("length", "must be >= track.wavelength_max");
}

}  // namespace wheelset::input
