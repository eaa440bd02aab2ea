#pragma once
// Evaluation of estimated tracks against the truth of a run (docs/evaluation.md): position error
// statistics in the lumen, body and belt frames, drift per distance travelled, heading error, and the
// relative-motion rejection on disturbance windows against the magnetic-only track.
#include "golden/common/records/samples.hpp"

#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wf::golden::eval {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The frame a track's positions are expressed in.
enum class TrackFrame {
  kLumen,  ///< odometry from the truth start point in the body axes (odometry-imu): compared as is
  kBelt,  ///< magnetic solver frame (magnetic, magnetofuse, odometry-mag); equals the body frame at rest
};

/// "lumen" / "belt".
std::string_view frame_name(TrackFrame f);

/// The frame a method reports in: lumen for "odometry-imu", belt for every other method.
TrackFrame default_frame(std::string_view method);

/// Error statistics of one quantity over the matched samples, mm. NaN when n == 0.
struct ErrorStats {
  std::size_t n = 0;
  double mean_mm = kNaN;
  double std_mm = kNaN;  ///< population standard deviation
  double rms_mm = kNaN;
  double max_mm = kNaN;
};

/// Heading error statistics, degrees. NaN when n == 0.
struct AngleStats {
  std::size_t n = 0;
  double mean_deg = kNaN;
  double rms_deg = kNaN;
  double max_deg = kNaN;
};

/// One disturbance window: a maximal run of truth samples with the flag set.
struct Window {
  double start_s = 0.0;                  ///< first truth sample time in the window, s
  double end_s = 0.0;                    ///< last truth sample time in the window, s
  std::size_t samples = 0;               ///< matched track samples inside
  double mean_error_mm = kNaN;           ///< E_method: mean lumen-frame error inside, mm
  double magnetic_mean_error_mm = kNaN;  ///< E_magnetic on the same window, mm (NaN: no magnetic track)
  double rejection = kNaN;               ///< 1 - E_method / E_magnetic
};

/// All windows of one kind (gut motion or belt motion) and their union.
struct Disturbance {
  std::vector<Window> windows;
  Window all;  ///< every sample of every window together (start/end: first and last window)
};

/// The evaluation of one track.
struct TrackReport {
  std::string file;    ///< track file as given
  std::string method;  ///< from the file name (empty if it does not follow track_<method>_<arith>.csv)
  std::string arith;
  TrackFrame frame = TrackFrame::kBelt;
  std::size_t samples = 0;  ///< rows in the track
  std::size_t matched = 0;  ///< rows matched to a truth sample
  ErrorStats lumen;         ///< |p - p_lumen|
  ErrorStats body;          ///< |p - p_body|
  ErrorStats belt;          ///< |p - p_belt| (belt-frame tracks only; n = 0 otherwise)
  double distance_travelled_mm = kNaN;  ///< truth path length between the first and last matched sample
  double final_error_mm = kNaN;         ///< lumen error at the last matched sample
  double drift_percent = kNaN;          ///< 100 * final_error / distance_travelled
  double net_distance_mm = kNaN;        ///< truth lumen displacement from the first to the last matched sample
  double distance_error_pct = kNaN;     ///< 100 * final_error / net_distance: Fig 4.4's distance error of a line
  double estimated_path_mm = kNaN;      ///< the track's path length over the matched rows, mm
  double path_scale_pct = kNaN;         ///< 100 * (estimated_path / distance_travelled - 1): odometry scale error
  double max_excursion_mm = kNaN;       ///< largest |p - p(first matched row)|: false motion of a still capsule
  AngleStats heading;                   ///< angle between track heading and truth heading / moment axis
  Disturbance gut;                      ///< gut_moving windows
  Disturbance belt_motion;              ///< belt_moving windows
  std::string magnetic_reference;       ///< file used as E_magnetic (empty if none)
};

/// Evaluation settings.
struct EvalOptions {
  /// Largest |t_track - t_truth| for a match, s; <= 0 = half the mean truth sample period.
  double time_tolerance_s = 0.0;
  std::optional<TrackFrame> frame;  ///< force a frame for every track (default: from the method name)
  bool verify = true;               ///< evaluate_run: check truth.csv against meta.json (when present) first
  /// Heading statistics skip the rows earlier than this after the first matched row, s (an AHRS start-up
  /// ramp, [ahrs] initialisation_period_s); 0 = every row.
  double heading_after_s = 0.0;
};

/// Evaluates one track. `magnetic` (may be null) is the magnetic-only track for the rejection ratio.
/// Throws std::invalid_argument if the truth is empty or its times are not increasing.
TrackReport evaluate_track(const std::vector<TruthSample>& truth, const std::vector<TrackSample>& track,
                           TrackFrame frame, const std::vector<TrackSample>* magnetic, const EvalOptions& options = {});

/// Angle between two directions (need not be unit length), deg: atan2(|a x b|, a . b), accurate near 0
/// and 180 deg. NaN when either vector is not finite or shorter than 1e-9. The one heading-error formula of
/// every report (evaluate, bench, precision).
double heading_error_deg(const Vec3& a, const Vec3& b);

/// One number measured on several independent runs (one per seed): their mean and the half-width of its
/// two-sided 95 % confidence interval, t(0.975, n − 1)·sd/√n with the sample sd (Student's t). Same unit as
/// the values; ci95 is NaN for fewer than two values, both NaN for none. Non-finite values are skipped.
struct SeedSummary {
  std::size_t n = 0;    ///< finite values used
  double mean = kNaN;
  double ci95 = kNaN;   ///< half-width: the interval is mean ± ci95
};

/// The mean and 95 % interval of `values` (one per seed).
SeedSummary summarize_seeds(const std::vector<double>& values);

/// Two-sided 95 % quantile of Student's t with `dof` degrees of freedom (≥ 1): exact table to 30, then
/// the Cornish-Fisher expansion around the normal 1.959964.
double student_t95(std::size_t dof);

/// Difference of a track from a reference track of the same run (e.g. fixed point against float).
struct TrackDifference {
  std::size_t samples = 0;  ///< rows in the track
  std::size_t matched = 0;  ///< rows matched to a reference row
  ErrorStats position;      ///< |p - p_reference|, mm
  AngleStats heading;       ///< heading_error_deg(heading, reference heading), deg
};

/// Compares `track` with `reference` row by row, matched by time with evaluate_track's rule: the nearest
/// reference row within EvalOptions::time_tolerance_s (<= 0: half the reference's mean sample period).
/// Throws std::invalid_argument if the reference is empty or its times are not increasing.
TrackDifference compare_tracks(const std::vector<TrackSample>& reference, const std::vector<TrackSample>& track,
                               const EvalOptions& options = {});

/// The evaluation of a run directory.
struct RunReport {
  std::string run_dir;
  std::string scenario;
  std::size_t truth_samples = 0;
  std::vector<TrackReport> tracks;
};

/// The track files of a run directory: every track_*.csv in it, sorted by name.
std::vector<std::filesystem::path> find_tracks(const std::filesystem::path& run_dir);

/// Reads RUN_DIR's truth and evaluates each track (default: find_tracks). The magnetic reference of a track
/// with arithmetic A is track_magnetic_A.csv among the given tracks or in RUN_DIR, else track_magnetic_float.csv.
/// Throws std::invalid_argument when the truth or a track is empty or a track matches no truth sample,
/// io::IntegrityError when truth.csv differs from meta.json (options.verify).
RunReport evaluate_run(const std::filesystem::path& run_dir, const std::vector<std::filesystem::path>& tracks,
                       const EvalOptions& options = {});

/// The report as a fixed-width text table (one row per track), for stdout.
std::string format_table(const RunReport& report);

/// The report as JSON text (NaN written as null), deterministic.
std::string report_json(const RunReport& report);

}  // namespace wf::golden::eval
