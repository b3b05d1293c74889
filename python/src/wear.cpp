// wheelset.wear: the wear-dynamics loop (`wheelset wear`, docs/model.md §8, docs/wear.md):
// without a directory kept in memory (study/wear_run_memory.hpp), with one through the study
// layer's wear run, which checkpoints every wear step there. On a bogie or a car the
// vehicle's loop (docs/model.md §29.14, study/vehicle_wear_run.hpp) with the CLI's files, in
// memory or into the directory with the CLI's checkpoint, which wear(resume=dir) continues.
#include "common.hpp"
#include "wheelset/config/vehicle_wear.hpp"
#include "wheelset/results/growth_csv.hpp"
#include "wheelset/results/reprofiling_csv.hpp"
#include "wheelset/results/wear_csv.hpp"
#include "wheelset/results/wear_summary_json.hpp"
#include "wheelset/study/wear_run.hpp"
#include "wheelset/study/vehicle_wear_run.hpp"
#include "wheelset/study/wear_run_memory.hpp"

namespace wheelset::python {

namespace {

// A run without a directory: its files' rows straight from the run, written only by save().
std::shared_ptr<FileResult> wear_in_memory(const Scenario& s) {
  auto run = std::make_shared<study::WearMemoryRun>();
  run_interruptible([&](const std::atomic<bool>& stop) {
    *run = study::run_wear_in_memory(s, [&stop](double, double) { return !stop; });
  });
  auto scenario = std::make_shared<const Scenario>(s);
  auto result = std::make_shared<FileResult>("wear");
  result->add_table("wear_history.csv", results::wear_history_table(run->history), [run](const std::string& path) {
    results::write_wear_history_csv(path, results::wear_history_text(run->history));
  });
  result->add_table("profile_snapshots.csv", results::profile_snapshots_table(run->snapshots), [run](const std::string& path) {
    results::write_profile_snapshots_csv(path, results::profile_snapshot_text(run->snapshots));
  });
  result->add_table("profiles.csv", results::profiles_table(run->state),
                    [run](const std::string& path) { results::write_profiles_csv(path, run->state); });
  result->add_table("frictional_work.csv", results::frictional_work_table(run->state),
                    [run](const std::string& path) { results::write_frictional_work_csv(path, run->state); });
  result->add_table("growth.csv", results::growth_table(run->growth),
                    [run](const std::string& path) { results::write_growth_csv(path, run->growth); });
  if (s.wear.reprofile)
    result->add_table("reprofiling.csv", results::reprofiling_table(run->state.reprofilings),
                      [run](const std::string& path) { results::write_reprofiling_csv(path, run->state.reprofilings); });
  result->add_summary("summary.json", results::wear_summary_document(s, run->state, std::nullopt, run->growth));
  return result;
}

// A bogie's or a car's run into out with the CLI's checkpoint (docs/wear.md §5a), or its
// resume (resume: out is the run's directory): the run's files, read back when asked for.
std::shared_ptr<FileResult> vehicle_wear_into(const Scenario* s, const std::string& dir) {
  run_interruptible([&](const std::atomic<bool>& stop) {
    Scenario resumed;
    if (s != nullptr) study::run_vehicle_wear_into(dir, *s, [&stop] { return !stop; });
    else study::resume_vehicle_wear(dir, resumed, [&stop] { return !stop; });
  });
  return std::make_shared<FileResult>("wear", dir);
}

// A bogie's or a car's run: `wheelset wear`'s files, kept in memory or written to out.
std::shared_ptr<FileResult> vehicle_wear(const Scenario& s, py::object out) {
  validate_for_vehicle_wear(s);
  if (!out.is_none()) return vehicle_wear_into(&s, std::string(py::str(py::module_::import("os").attr("fspath")(out))));
  auto run = std::make_shared<study::VehicleWearRun>();
  run_interruptible([&](const std::atomic<bool>& stop) { *run = study::run_vehicle_wear(s, [&stop] { return !stop; }); });
  auto result = std::make_shared<FileResult>("wear");
  result->add_table("vehicle_wear_history.csv", results::vehicle_wear_history_table(run->history),
                    [run](const std::string& path) { results::write_vehicle_wear_history_csv(path, run->history); });
  result->add_table("vehicle_profiles.csv", results::vehicle_profiles_table(run->state),
                    [run](const std::string& path) { results::write_vehicle_profiles_csv(path, run->state); });
  if (!run->state.last_work.empty())
    result->add_table("vehicle_frictional_work.csv", results::vehicle_frictional_work_table(run->state),
                      [run](const std::string& path) { results::write_vehicle_frictional_work_csv(path, run->state); });
  result->add_summary("summary.json", results::vehicle_wear_document(s, run->state, run->interrupted));
  return result;
}

std::shared_ptr<FileResult> wear(py::object scenario, py::object out, py::object resume) {
  if (scenario.is_none() == resume.is_none())
    throw std::invalid_argument("wear: give either a scenario (with out=DIR or none) or resume=DIR");
  if (!resume.is_none() && !out.is_none())
    throw std::invalid_argument("wear: resume continues in its own directory; drop out");
  if (!scenario.is_none() && as_scenario(scenario).parameters.vehicle.vehicle != Vehicle::wheelset)
    return vehicle_wear(as_scenario(scenario), out);
  if (out.is_none() && resume.is_none()) return wear_in_memory(as_scenario(scenario));
  const py::object fspath = py::module_::import("os").attr("fspath");
  if (!resume.is_none()) {
    const std::string dir = std::string(py::str(fspath(resume)));
    if (study::holds_vehicle_wear_checkpoint(dir)) return vehicle_wear_into(nullptr, dir);
  }
  study::WearRunOptions ro;
  ro.resume = !resume.is_none();
  ro.out_dir = std::string(py::str(fspath(ro.resume ? resume : out)));
  const Scenario* fresh = ro.resume ? nullptr : &as_scenario(scenario);  // with the GIL
  run_interruptible([&](const std::atomic<bool>& stop) {
    study::WearRunOptions o = ro;
    o.progress = [&stop](double, double) { return !stop; };
    if (fresh == nullptr) study::run_wear(o);
    else study::run_wear(*fresh, o);
  });
  // the run's directory is its checkpoint and its result: the files it wrote
  return std::make_shared<FileResult>("wear", ro.out_dir);
}

const char* wear_doc =
    "wear(scenario, out=None) -> FileResult;  wear(resume=DIR) -> FileResult\n\n"
    "Circumferential wear of both wheels and its feedback on the dynamics, as `wheelset wear`\n"
    "(docs/model.md §8, docs/wear.md): simulate with frozen radius profiles, average the\n"
    "frictional work per segment over [wear] n_rev revolutions, wear the profiles by an adaptive\n"
    "step, repeat to [wear] distance [m].\n\n"
    "out     the run's directory: every wear step is checkpointed there, so an interrupted run\n"
    "        continues with wear(resume=out) or `wheelset wear --resume out`; None: the run is\n"
    "        kept in memory (no checkpoint; Ctrl-C loses it) and written only by save(dir)\n\n"
    "result['wear_history'], ['profiles'], ['profile_snapshots'], ['frictional_work'] have the\n"
    "columns of their files (SI units; radii [m] per segment angle [rad]); result.summary is\n"
    "summary.json; result.save(dir) writes the files of `wheelset wear --out dir`. The GIL is\n"
    "released; Ctrl-C raises KeyboardInterrupt after the wear step that runs (its checkpoint kept).\n\n"
    "On a bogie or a car (docs/model.md §29.14): result['vehicle_wear_history'],\n"
    "['vehicle_profiles'], ['vehicle_frictional_work'] with every wheel's columns (wheelsetK.);\n"
    "out gets `wheelset wear --out out`'s files and checkpoint (docs/wear.md §5a), which\n"
    "wear(resume=out) or `wheelset wear --resume out` continues.";

}  // namespace

void bind_wear(py::module_& m) {
  m.def("wear", &wear, py::arg("scenario") = py::none(), py::arg("out") = py::none(), py::arg("resume") = py::none(),
        wear_doc);
}

}  // namespace wheelset::python
