#pragma once
// The stages of the paper's study (paper/paper_study.hpp), one file each, and what they
// share: the study's fixed choices (docs/figures.md), the context of one study and what
// each stage found, for the claims, study.json and the composite figures.

#include <array>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelset/analysis/continuation.hpp"
#include "wheelset/analysis/creep_curve.hpp"
#include "wheelset/sweeps/gpe_tolerance.hpp"
#include "wheelset/analysis/linear_stability.hpp"
#include "wheelset/sweeps/monte_carlo.hpp"
#include "wheelset/analysis/psd.hpp"
#include "wheelset/analysis/shooting.hpp"
#include "wheelset/analysis/speed_ramp.hpp"
#include "wheelset/sweeps/stability_map.hpp"
#include "wheelset/sweeps/vehicle_tolerance.hpp"
#include "wheelset/analysis/vehicle_stability.hpp"
#include "wheelset/analysis/vertical_response.hpp"
#include "wheelset/config/scenario.hpp"
#include "wheelset/results/sweep_summary_json.hpp"
#include "paper/paper_study.hpp"
#include "wheelset/study/wear_run.hpp"
#include "wheelset/wear/profile_analysis.hpp"

namespace wheelset::paper {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double deg = std::numbers::pi / 180.0;

// The study's fixed choices (docs/figures.md explains them).
constexpr double paper_speed = 25.0;    // the paper's running speed of Figs. 7-9 [m/s]
constexpr double map_beta = 45.0 * deg;  // Fig. 5: the paper does not state beta; the Fig. 8 case
constexpr double fig6_gpe = 1.0e-3;     // Fig. 6 "with GPE" [m], beta = 45 deg
constexpr double fig7_gpe = 0.2e-3;     // Fig. 7 "with GPE" [m], beta = 45 deg (the Fig. 8 case)
constexpr double fig8_gpe = 0.2e-3;     // Fig. 8 [m], beta = 45 deg
constexpr double fig9_gpe = 0.4e-3;     // Fig. 9 [m], beta = 180 deg
constexpr int stage_count = 13;
// The Hopf search of every linear critical speed of the study: a scan of the range, then
// bisection (docs/model.md §10.1) [m/s].
constexpr double vcr_scan_from = 1.0, vcr_scan_to = 1000.0, vcr_tolerance = 1e-4;
constexpr int vcr_scan_points = 400;
// The GPE tolerance stage: its number, the speeds the report answers for [m/s], and the shop
// tolerance whose violation probability it states [m] (the paper's practical limit).
constexpr int tolerance_stage = 7;
constexpr std::array<double, 3> tolerance_named_speeds = {100.0, 160.0, 200.0};
constexpr double shop_tolerance = 0.3e-3;
// The contact-model stage: the speeds of its GPE limits [m/s] (docs/contact.md).
constexpr int contact_table_stage = 8;
constexpr std::array<double, 2> contact_table_speeds = {100.0, 200.0};
// The track model's stage (docs/model.md §21): its number, every how many of Fig. 5's speeds
// its map runs (a track point costs ~6 rigid ones; quick, full), and the speeds of the
// linear load amplitude curve.
constexpr int track_stage = 9;
constexpr std::size_t track_speed_stride_quick = 3, track_speed_stride = 6;
constexpr int load_speed_points = 200;
// The stages of the real profiles (docs/model.md §27), the irregular track (§28) and the car
// (§29), after the track model's.
constexpr int real_profiles_stage = 10, irregular_track_stage = 11, car_stage = 12;
// The profiles' tolerance runs at this speed too [m/s]: at 100 m/s S1002 / UIC60 1:40 hunts
// from the hunting start already at e = 0 (its nonlinear critical speed lies below).
constexpr double profiles_low_speed = 50.0;
// The point runs of the irregular track's and the car's stages, settle and window [s]: the
// quick study's, in both studies (each point there costs several of the paper's).
constexpr double short_settle = 1.0, short_window = 0.5;
// The soft primary suspension of docs/stability.md §8, the likely reading of the paper's
// stiffnesses: the study's second model column [N/m per axle box].
constexpr double soft_s_x = 0.3e6;
constexpr double soft_s_y = 0.1e6;
// Speeds at which the summary states the admissible GPE (the nearest map speed is used) [m/s].
inline constexpr double summary_speeds[] = {25.0, 50.0, 100.0, 150.0, 200.0};
// The out-of-roundness at which the summary states the distance run: peak to peak of the
// segment radii [m]: a stated threshold that the 100000 km run approaches, below the
// reprofiling limit limit_oor of the wear runs (docs/model.md §15).
constexpr double oor_threshold = 0.1e-3;

// One study as it runs: its options, where it writes, the numbers of study.json so far.
struct Context {
  explicit Context(const PaperStudyOptions& o) : options(o), out(o.out_dir), quick(o.quick) {}

  const PaperStudyOptions& options;
  fs::path out;
  bool quick = false;
  int threads = 1;
  Parameters p0;  // docs/model.md §2 defaults, e = 0
  json numbers;
  json timings = json::object();
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();

  bool stop_requested() const { return options.stop != nullptr && options.stop->load(std::memory_order_relaxed); }
  void progress(int stage, const std::string& name, double fraction) const {
    if (options.progress) options.progress(stage, stage_count, name, fraction);
  }
  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }
};

// The centred wheelset with one creep law: its linear critical speed, and the law's creep
// curve over the lateral creepage 0 ... creep_curve_xi_max on the paper's patch.
struct LawResult {
  std::string label;
  ContactSettings settings;
  LinearCriticalSpeed lin;
  std::vector<CreepPoint> curve;
};
constexpr double creep_curve_xi_max = 0.004;  // [-], beyond the saturation of the paper's law (0.003)

// Stage 1: linear stability of e = 0, its hunting branch, v_cr(e) of the forced response.
struct LinearStage {
  LinearCriticalSpeed lin0;
  double v_cr0 = nan;
  ContinuationResult cont0;
  RampOptions ramp;  // also used by Fig. 6
  RampResult ramp0;
  double v_lim0 = nan;
  ShootingOptions shooting;  // also used by Fig. 6
  std::vector<double> e_list;
  double vcr_e_min = nan, vcr_e_max = nan;
  int vcr_e_found = 0;
  LinearCriticalSpeed lin_soft;  // the soft suspension (soft_s_x, soft_s_y), e = 0
  ContinuationResult cont_soft;
  std::vector<LawResult> laws;   // the creep laws of docs/model.md §13, e = 0
};

// Stage 2: the stability map over speed x GPE.
struct MapStage {
  sweeps::MapOptions options;
  std::size_t points = 0;
  double e_lim_25 = nan, e_lim_min = nan, e_lim_min_speed = nan;
  sweeps::LimitingCriterion e_lim_25_by = sweeps::LimitingCriterion::none;
  std::map<std::string, int> class_count;
};

// Stage 3: bifurcation sweeps without and with GPE.
struct BifurcationStage {
  std::vector<double> sweep;
  double v_cr6 = nan, v_lim6 = nan;
};

// Stage 4: runs at the paper's speed and their spectra.
struct PsdStage {
  Spectrum sp0, sp1;
  double rms0 = 0.0, rms1 = 0.0, f_rot = 0.0;
  // Numerical noise floor of the spectra [(m/s^2)^2/Hz]: white noise of standard deviation
  // rtol x the larger RMS (the integrator's relative error bound) spread over 0..fs/2.
  double noise_floor = 0.0;
  double rtol = 0.0;  // of the runs [-]
};

// Dominant circumferential order of a per-segment quantity (largest DFT amplitude, n >= 1)
// and its relative modulation (max - min)/mean.
struct Periodicity {
  int order = 0;
  double amplitude = 0.0;   // of that order [unit of w]
  double modulation = 0.0;  // (max - min)/mean [-]
};
Periodicity periodicity(const std::vector<double>& w);

// Stage 5: frictional work per segment of the Fig. 8 case.
struct WorkStage {
  study::WearRunReport run;
  Periodicity left;
};

// Stage 6: wear of the Fig. 9 case.
struct WearStage {
  study::WearRunReport run;
  wear::ProfileStats profile;  // left wheel at the end
  int dominant = 1;            // dominant harmonic order of the left wheel
  double second = 0.0;         // next largest harmonic amplitude [m]
  double work_first = 0.0, work_last = 0.0;  // left frictional work per revolution [J]
};

// Stage 7: the GPE tolerance over every phase and its Monte Carlo counterpart.
struct ToleranceStage {
  sweeps::ToleranceOptions search;
  std::vector<sweeps::ToleranceResult> results;
  sweeps::MonteCarloOptions sampling;
  std::vector<sweeps::ViolationProbability> probability;
};

// The GPE limit of one contact model at one speed, e_L = e_R at beta = map_beta: a bisection
// in e as the tolerance search's (sweeps/gpe_tolerance.hpp), after the point e = 0.
struct ContactGpeLimit {
  double speed = 0.0;        // [m/s]
  bool any = false;          // e = 0 is admissible (else limit.limited_by says why not)
  sweeps::PhaseLimit limit;
  // FASTSIM's limit from a stand-in law on its slopes plus a check point
  // (sweeps::lift_limit_from_stand_in): that law, and the points assessed on it
  bool from_stand_in = false;
  CreepLaw stand_in_law = CreepLaw::shen_hedrick_elkins;
  int stand_in_points = 0;
};

// One row of the contact-model table: one contact model on the paper's wheelset.
struct ContactTableRow {
  std::string label;
  ContactSettings settings;
  LinearCriticalSpeed lin;                                  // e = 0
  std::array<ContactGpeLimit, contact_table_speeds.size()> gpe_limit;
  wear::SimulationStatus work_status = wear::SimulationStatus::Ok;
  std::array<double, 2> work_per_rev = {nan, nan};  // Fig. 8 case, left and right wheel [J]
};

// Stage 8: every contact model of docs/model.md §13-§14 on the paper's cases.
struct ContactTableStage {
  int fastsim_grid = 0;  // FASTSIM's nx = ny in this study [-]
  std::vector<ContactTableRow> rows;
};

// Stage 9: the GPE limit on the track vertical model and the load amplitude per unit GPE.
struct TrackStage {
  sweeps::MapOptions options;
  std::size_t stride = 1;  // the map runs at Fig. 5's speeds 0, stride, 2 stride, ...
  std::vector<sweeps::GpeLimit> track, rigid;  // at options.speeds: the track map's, Fig. 5's
  std::vector<LoadAmplitudePoint> load;
  // below v_cr of e = 0, the speed where the track limit is the smallest share of the rigid one
  double min_ratio = nan, min_ratio_speed = nan, min_ratio_track = nan, min_ratio_rigid = nan;
  sweeps::LimitingCriterion min_ratio_by = sweeps::LimitingCriterion::none;
  double max_ratio = nan, max_ratio_speed = nan;  // the largest share, and its speed
  // the largest in-phase load amplitude per unit GPE [N/m], its speed [m/s] and rotation
  // frequency [Hz], and the rigid model's m_w Omega^2 there [N/m]
  double peak_load = nan, peak_speed = nan, peak_frequency = nan, peak_rigid = nan;
  // the tolerance over every phase on the track model (the study's first answer): at the
  // speed where the rotation meets the bounce mode [m/s] (that mode's frequency [Hz]) and
  // at tolerance_named_speeds; the smallest of them, its speed and binding criterion
  double resonance_speed = nan, bounce_frequency = nan;
  sweeps::ToleranceOptions tolerance_options;
  std::vector<sweeps::ToleranceResult> tolerance;
  double smallest_speed = nan, smallest_e_tol = nan, smallest_unbalance_g_m = nan;
  double resonance_e_tol = nan, resonance_rotation_hz = nan;  // at resonance_speed [m], [Hz]
  sweeps::LimitingCriterion smallest_by = sweeps::LimitingCriterion::none;
};

// Stage 10: S1002 / UIC60 1:40 against the cone: v_cr, the tolerance, the frictional work.
struct RealProfilesStage {
  GeometrySettings settings;  // the profiles and the track layout of the table
  LinearCriticalSpeed lin;    // e = 0
  sweeps::ToleranceOptions search;
  std::vector<sweeps::ToleranceResult> tolerance;  // at profiles_low_speed, tolerance_named_speeds
  std::vector<sweeps::ToleranceResult> cone_low;   // the paper's cone at profiles_low_speed
  wear::SimulationStatus work_status = wear::SimulationStatus::Ok;
  std::array<double, 2> work_per_rev = {nan, nan};  // Fig. 8 case, left and right wheel [J]
};

// Stage 11: the track model's tolerance on ERRI B176 low and high level tracks.
struct IrregularTrackStage {
  sweeps::ToleranceOptions search;
  std::array<std::vector<sweeps::ToleranceResult>, 2> levels;  // erri_low, erri_high
};

// Stage 12: the car's tolerance over every phase of every wheel (docs/model.md §29.10).
constexpr double car_probe_gpe = 1e-4;  // the single-wheel responses' GPE [m], as §29.10's
struct CarStage {
  VehicleCriticalSpeed lin;  // e = 0
  sweeps::ToleranceOptions search;
  std::vector<sweeps::VehicleToleranceResult> tolerance;  // at tolerance_named_speeds
};

struct StudyStages {
  LinearStage linear;
  MapStage map;
  BifurcationStage bifurcation;
  PsdStage psd;
  WorkStage work;
  WearStage wear;
  ToleranceStage tolerance;
  ContactTableStage contact;
  TrackStage track;
  RealProfilesStage profiles;
  IrregularTrackStage irregular;
  CarStage car;
};

// Each stage writes its result directory and its numbers; false: stopped before its end.
bool run_linear_stability(Context& c, LinearStage& r);
// Part of stage 1: v_cr of e = 0 and the creep curve with each creep law (LinearStage::laws).
void contact_law_comparison(Context& c, LinearStage& r);
bool run_fig5_map(Context& c, const LinearStage& lin, MapStage& r);
bool run_fig6_bifurcation(Context& c, const LinearStage& lin, BifurcationStage& r);
bool run_fig7_psd(Context& c, PsdStage& r);
bool run_fig8_work(Context& c, WorkStage& r);
bool run_fig9_wear(Context& c, WearStage& r);
bool run_tolerance(Context& c, ToleranceStage& r);
bool run_contact_table(Context& c, ContactTableStage& r);
bool run_track_model(Context& c, const LinearStage& lin, const MapStage& fig5, TrackStage& r);
bool run_real_profiles(Context& c, RealProfilesStage& r);
bool run_irregular_track(Context& c, const TrackStage& perfect, IrregularTrackStage& r);
bool run_car(Context& c, CarStage& r);
// vehicle_gpe_tolerance's e_tol at one speed whose e = 0 is admissible, over `candidates`,
// with fewer points: in rounds, as many candidates as threads bisected in full, every other
// assessed at the smallest e_lim so far (again when it falls) and bisected in a later round
// only where it fails there. Where admissibility is monotone in e (docs/model.md §16.1) e_tol,
// next_gpe and the criterion are vehicle_gpe_tolerance's; in any case every candidate not
// bisected is admissible at the e_tol returned. checks: the points assessed at those e.
sweeps::VehicleToleranceResult min_over_candidates(const Parameters& p, double speed,
                                                   const std::vector<sweeps::WheelPhases>& candidates,
                                                   const sweeps::ToleranceOptions& o, int& checks);
// Part of stage 9: the track model's tolerance over every phase, up to speed v_max [m/s].
bool run_track_tolerance(Context& c, double v_max, TrackStage& r);

struct Claim {
  std::string id, quantity, paper, model, verdict, why;
};
// The paper's claims against the numbers of the stages.
std::vector<Claim> paper_claims(const StudyStages& s);
// The model's value of claim `id` with the soft suspension (LinearStage::lin_soft), or
// what this study does not compute for it.
std::string soft_suspension_value(const std::string& id, const LinearStage& L);

struct FigureTally {
  int figures = 0;
  std::vector<std::string> errors, notes;
};
// Stage 8: the figures of every result directory and the two composites (Figs. 6, 7).
FigureTally render_figures(const Context& c, const StudyStages& s);
// The track model's two composites (GPE limit of both models, load amplitude), into d_fig.
void render_track_figures(const fs::path& d_fig, const Context& c, const TrackStage& t, FigureTally& tally);

// Stage 11's figure, into irregular_track/figures/ (without a manifest: the report shows it in its section).
void render_irregular_figure(const Context& c, const TrackStage& perfect, const IrregularTrackStage& r,
                             FigureTally& tally);

// The result directories, relative to the study's directory.
inline const char* const dir_linear = "stability";
inline const char* const dir_map = "fig5_map";
inline const char* const dir_bifurcation = "fig6_bifurcation";
inline const char* const dir_psd = "fig7_psd";
inline const char* const dir_work = "fig8_work";
inline const char* const dir_wear = "fig9_wear";
inline const char* const dir_tolerance = "tolerance";
inline const char* const dir_track = "track_model";
inline const char* const dir_real_profiles = "real_profiles";
inline const char* const dir_irregular = "irregular_track";
inline const char* const dir_car = "car";

// helpers
// The map-point runs of Fig. 5, which the tolerance and the contact-model stages share, so
// that all answer the same question.
sweeps::MapOptions paper_point_runs(const Context& c);
// The GPE tolerance search of the rigid and the track model's stages (speeds left empty):
// up to 3 mm, the phases and refinement levels of the study's size.
sweeps::ToleranceOptions paper_tolerance_search(const Context& c);
std::string g(double v, int digits = 4);  // %g with `digits` digits; "none" if not finite
json jnum(double v);                      // v, or null if not finite
std::vector<double> linspace(double a, double b, int n);
Parameters with_gpe(Parameters p, double e, double beta);
void fresh_dir(const fs::path& d);
// The tolerance per speed for study.json (speed [m/s], any, e_tol [m] and unbalance_tol_g_m,
// worst_beta [rad], worst_case, limited_by, points); e_tol null where e = 0 is not admissible.
json tolerance_allowable_json(const std::vector<sweeps::ToleranceResult>& results, double m_w);
// The marks of v_cr of e = 0 and of v_lim where it lies apart from it, labelled "<label> = v m/s".
std::vector<results::SpeedMark> speed_marks(double v_cr, double v_lim, const std::string& v_cr_label,
                                       const std::string& v_lim_label);
// The wear run of Figs. 8 and 9 as a scenario built here (docs/figures.md).
Scenario paper_wear_scenario(const std::string& name, double e, double beta, double distance, double interval,
                             bool quick);
// Stage `stage` of a wear figure: the run of s into a fresh DIR/dir (wear format);
// false if it was stopped.
bool run_wear_stage(Context& c, int stage, const std::string& title, const char* dir, const Scenario& s,
                    study::WearRunReport& run);

}  // namespace wheelset::paper
