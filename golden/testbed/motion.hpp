#pragma once
// Capsule motion along the lumen centre line: a list of segments (stationary, constant speed,
// peristalsis forward/back, surge pushes, scripted arc positions, random bursts) compiled into smooth
// moves. Every move starts and ends at rest with raised-cosine speed ramps, so speed and acceleration
// are continuous. Also the capsule's roll about its long axis.
#include "golden/testbed/rng.hpp"

#include <vector>

namespace wf::golden {

/// What one motion segment does.
enum class MotionKind { kStationary, kConstant, kPeristalsis, kSurge, kScripted, kBursts };

/// A closed interval a value is drawn uniformly from, in the units of the field that holds it.
struct UniformRange {
  double lo = 0.0;
  double hi = 0.0;
};

/// A bursts segment (a long exam): rest ~ exponential(mean_rest_s), push length and speed uniform in their
/// ranges, and with probability back_probability a step back of back_fraction of the push.
struct BurstSettings {
  double mean_rest_s = 120.0;               ///< mean rest between pushes, s
  UniformRange push_m{0.01, 0.08};          ///< push length, m
  UniformRange speed_mps{0.005, 0.03};      ///< push speed, m/s
  double back_probability = 0.2;            ///< chance of a step back after a push
  double back_fraction = 0.3;               ///< step back as a fraction of the push
};

/// One [[motion]] segment of a scenario. Lengths in m, times in s, speeds in m/s, angles in rad.
struct MotionSegment {
  MotionKind kind = MotionKind::kStationary;
  double duration_s = 0.0;       ///< stationary: rest time; bursts: total time of the segment
  double distance_m = 0.0;       ///< constant: signed distance; peristalsis: forward per cycle; surge: per push
  double speed_mps = 0.01;       ///< cruise speed of each move
  double ramp_s = 0.2;           ///< time to reach cruise speed (raised cosine)
  double back_m = 0.0;           ///< peristalsis: backward distance per cycle
  int cycles = 1;                ///< peristalsis cycles / surge pushes
  double rest_s = 0.0;           ///< peristalsis / surge: rest after each move
  std::vector<double> times_s{}; ///< scripted: knot times relative to the segment start (first 0)
  std::vector<double> arc_m{};   ///< scripted: arc offsets at the knots relative to the segment start
  double roll_rate_rad_s = 0.0;  ///< roll rate about the capsule axis during the segment
  bool squeeze = false;          ///< the gut contracts around the capsule: every camera touches the wall
  BurstSettings bursts{};        ///< bursts: how the pushes are drawn
};

/// One smooth move: from rest at s0 to rest at s0 + ds, peak speed v, raised-cosine ramps of r seconds.
struct Move {
  /// The move that starts at `t0_s` from arc `s0_m` by `ds_m` (≠ 0) at up to `speed_mps` (> 0), with ramps
  /// of `ramp_s` (a negative ramp is none). Its peak speed and duration follow: a move too short to reach
  /// the speed within its two ramps peaks lower.
  Move(double t0_s, double s0_m, double ds_m, double speed_mps, double ramp_s);
  double t0;        ///< start time, s
  double duration;  ///< from rest to rest, s
  double s0;        ///< arc at the start, m
  double ds;        ///< arc travelled (signed), m
  double v;         ///< peak speed, m/s
  double ramp;      ///< each ramp's length, s
};

/// A segment's time span with its roll rate and squeeze flag.
struct SegmentSpan {
  double t0 = 0.0;
  double t1 = 0.0;
  double roll_rate_rad_s = 0.0;
  double roll0_rad = 0.0;
  bool squeeze = false;
};

/// The capsule's arc position and roll over time, compiled from the segments.
class ArcMotion {
 public:
  /// Compiles the segments. The capsule starts at `s_start` on a path of length `path_length`
  /// (moves are clipped to the path); `rng` draws the bursts. Throws std::invalid_argument.
  ArcMotion(const std::vector<MotionSegment>& segments, double s_start, double path_length,
            double roll0_rad, Rng& rng);
  /// Arc position at time t, m.
  double arc(double t) const;
  /// Total distance travelled up to time t (sum of |ds|), m.
  double travelled(double t) const;
  /// Roll angle at time t, rad.
  double roll(double t) const;
  /// True when the gut squeezes the capsule at time t.
  bool squeezed(double t) const;
  /// End time of the last segment, s.
  double end_time() const { return end_time_; }
  /// The compiled moves (for inspection and tests).
  const std::vector<Move>& moves() const { return moves_; }

 private:
  const SegmentSpan* span_at(double t) const;
  std::vector<Move> moves_;
  std::vector<double> travelled_before_;  // sum of |ds| of moves before each move
  std::vector<SegmentSpan> spans_;
  double s_start_ = 0.0;
  double end_time_ = 0.0;
};

/// Offset travelled at time tau into a move (0 <= tau <= duration), m, signed like ds.
double move_offset(const Move& m, double tau);

}  // namespace wf::golden
