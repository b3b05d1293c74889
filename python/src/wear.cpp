// wheelset.wear: the wear-dynamics loop (`wheelset wear`, docs/model.md §8, docs/wear.md)
// through the study layer's wear run, which checkpoints every wear step in its directory.
#include "common.hpp"
#include "wheelset/study/wear_run.hpp"

namespace wheelset::python {

namespace {

std::shared_ptr<FileResult> wear(py::object scenario, py::object out, py::object resume) {
  if (scenario.is_none() == resume.is_none())
    throw std::invalid_argument("wear: give either a scenario (with out=DIR or none) or resume=DIR");
  if (!resume.is_none() && !out.is_none())
    throw std::invalid_argument("wear: resume continues in its own directory; drop out");
  const py::object fspath = py::module_::import("os").attr("fspath");
  study::WearRunOptions ro;
  ro.resume = !resume.is_none();
  const bool own_dir = out.is_none() && !ro.resume;
  ro.out_dir = ro.resume ? std::string(py::str(fspath(resume)))
                         : own_dir ? private_directory("wear").string() : std::string(py::str(fspath(out)));
  const Scenario* fresh = ro.resume ? nullptr : &as_scenario(scenario);  // with the GIL
  try {
    run_interruptible([&](const std::atomic<bool>& stop) {
      study::WearRunOptions o = ro;
      o.progress = [&stop](double, double) { return !stop; };
      if (fresh == nullptr) study::run_wear(o);
      else study::run_wear(*fresh, o);
    });
  } catch (...) {
    std::error_code ec;
    if (own_dir) std::filesystem::remove_all(ro.out_dir, ec);
    throw;
  }
  return std::make_shared<FileResult>("wear", ro.out_dir, own_dir);
}

const char* wear_doc =
    "wear(scenario, out=None) -> FileResult;  wear(resume=DIR) -> FileResult\n\n"
    "Circumferential wear of both wheels and its feedback on the dynamics, as `wheelset wear`\n"
    "(docs/model.md §8, docs/wear.md): simulate with frozen radius profiles, average the\n"
    "frictional work per segment over [wear] n_rev revolutions, wear the profiles by an adaptive\n"
    "step, repeat to [wear] distance [m].\n\n"
    "out     the run's directory: every wear step is checkpointed there, so an interrupted run\n"
    "        continues with wear(resume=out) or `wheelset wear --resume out`; None: a private\n"
    "        directory removed with the result\n\n"
    "result['wear_history'], ['profiles'], ['profile_snapshots'], ['frictional_work'] have the\n"
    "columns of their files (SI units; radii [m] per segment angle [rad]); result.summary is\n"
    "summary.json; result.save(dir) writes the files of `wheelset wear --out dir`. The GIL is\n"
    "released; Ctrl-C raises KeyboardInterrupt after the wear step that runs (its checkpoint kept).";

}  // namespace

void bind_wear(py::module_& m) {
  m.def("wear", &wear, py::arg("scenario") = py::none(), py::arg("out") = py::none(), py::arg("resume") = py::none(),
        wear_doc);
}

}  // namespace wheelset::python
