#include "wheelset/study/timeseries_run.hpp"

#include <span>

#include "wheelset/results/timeseries_csv.hpp"

namespace wheelset::study {

// If a sample's outputs are not finite where its state is (simulate ends the run there as
// a blow-up; simulate_states cannot know and goes on), the writer commits nothing and the
// run goes again with simulate, whose rows and summary are then the run's: the run is
// deterministic, so the same up to there. The first writer is gone, uncommitted, before
// the second opens the same file.
RunSummary run_to_timeseries(const RunSpec& spec, const std::string& csv_path, const ProgressFn& progress) {
  const bool vertical = spec.parameters.vertical.model == VerticalModel::Track;
  {
    const SampleOutputs outputs(spec);
    results::TimeseriesWriter writer(
        csv_path, vertical,
        [&outputs](double t, std::span<const double> state, State& x, Outputs& o) {
          return outputs.evaluate(t, state, x, o);
        },
        outputs.state_size());
    const RunSummary r = simulate_states(
        spec, outputs, [&writer](double t, std::span<const double> state) { writer.write_state(t, state); }, progress);
    if (writer.commit()) return r;
  }
  results::TimeseriesWriter writer(csv_path, vertical);
  const RunSummary r =
      simulate(spec, [&writer](double t, const State& x, const Outputs& o) { writer.write(t, x, o); }, progress);
  writer.commit();
  return r;
}

}  // namespace wheelset::study
