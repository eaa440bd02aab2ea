#pragma once
// MagnetOFuse (thesis §5.2.3, docs/fusion.md): a complementary filter that mixes the absolute magnetic fix
// with side-wall camera odometry along the magnet's moment, with a dynamic mixing coefficient alpha.
//   D = D_mx h                                                      (eq 5.11)
//   P = alpha P_mag + (1 - alpha) (P_prev + D)                      (eq 5.12 + fusion; the thesis's
//                                                                     "(alpha - 1)" is a slip for 1 - alpha)
//   alpha = alpha_min + (alpha_max - alpha_min) min(|D_mx| / disp_alpha_max, 1)   (|D_mx| in counts)
// The filter runs once per belt sample (disp_alpha_max is in camera counts per sample, Fig 5.12). P_mag
// is the latest magnetic fix, aged to the current sample by the odometry since the fix's time, so a fix
// computed from an averaged window does not pull the track back by the window's lag.
#include "golden/common/records/samples.hpp"
#include "golden/common/config/config.hpp"

#include <optional>
#include <vector>

namespace wf::golden::fusion {

/// Settings of the complementary filter ([fusion] of Fig 5.12).
struct MagnetOFuseSettings {
  double alpha_min = 0.01;        ///< alpha at rest, unitless
  double alpha_max = 0.1;         ///< alpha at |D_mx| >= disp_alpha_max, unitless
  double disp_alpha_max = 70.0;   ///< |D_mx| where alpha reaches alpha_max, camera counts per sample
  double dx_coef_cm = FusionConfig{}.dx_coef;  ///< camera scale, cm per count
  std::optional<double> fixed_alpha;  ///< set: alpha is this constant (the thesis's alpha study, Fig 6.1)
  bool age_fix_by_odometry = true;    ///< add the odometry since the fix's time to P_mag
  int min_squal = 1;              ///< a camera at or above this surface quality touches the wall
};

/// The mixing coefficient for an axial displacement of `d_mx_counts` in one sample (the alpha law above).
double dynamic_alpha(const MagnetOFuseSettings& s, double d_mx_counts);

/// Axial displacement of one sample in counts: mean dx of the cameras in wall contact (0 if none).
double axial_counts(const std::vector<CameraReport>& cameras, int min_squal);

/// One magnetic fix as the fusion sees it (belt frame).
struct MagFix {
  double t_s = 0.0;              ///< time the fix stands for, s
  Vec3 p_m = Vec3::Zero();       ///< magnet position, m
  Vec3 h = Vec3::UnitX();        ///< unit moment = direction of travel
};

/// The host's P_mag: the newest magnetic fix, aged to the current belt sample by the odometry since
/// the fix's time (when MagnetOFuseSettings::age_fix_by_odometry). One implementation for the float
/// MagnetOFuse and for the chip driver, which sends this fix to the chip with every belt sample.
class AgedFix {
 public:
  /// Over `belt`, with `fixes` sorted by the belt sample at which each became available
  /// (`available_at`, same length; throws std::invalid_argument otherwise). Keeps references.
  AgedFix(const std::vector<BeltSample>& belt, const std::vector<MagFix>& fixes,
          const std::vector<std::size_t>& available_at, const MagnetOFuseSettings& s);
  /// Moves to belt sample `k` (call for k = 0, 1, 2, ... in order): ages the held fix by this sample's
  /// odometry, then takes every fix available at `k`. Returns the aged newest fix, if any yet.
  const std::optional<MagFix>& advance(std::size_t k);
  /// Axial displacement of the sample last advanced to, camera counts.
  double counts() const { return counts_; }

 private:
  const std::vector<BeltSample>& belt_;
  const std::vector<MagFix>& fixes_;
  const std::vector<std::size_t>& available_at_;
  MagnetOFuseSettings s_;
  double m_per_count_;
  std::size_t next_ = 0;
  double counts_ = 0.0;
  std::optional<MagFix> latest_;
};

/// The filter state, advanced one belt sample at a time.
class MagnetOFuse {
 public:
  /// Filter with `settings`; it starts at the first fix it is given.
  explicit MagnetOFuse(const MagnetOFuseSettings& settings) : s_(settings) {}
  /// Advances by one sample with camera displacement `d_mx_counts`; `fix` is P_mag (already aged) when
  /// one is available. Returns false while no fix has been seen yet (no position).
  bool step(double d_mx_counts, const std::optional<MagFix>& fix);
  /// Current fused position, m.
  const Vec3& position() const { return p_m_; }
  /// Current heading (moment direction of the latest fix), unit.
  const Vec3& heading() const { return h_; }
  /// Alpha used in the last step, unitless.
  double alpha() const { return alpha_; }

 private:
  MagnetOFuseSettings s_;
  bool started_ = false;
  Vec3 p_m_ = Vec3::Zero();
  Vec3 h_ = Vec3::UnitX();
  double alpha_ = 0.0;
};

/// Which track to build from the belt samples and the magnetic fixes.
enum class TrackKind {
  kMagnetOFuse,  ///< the fused track (alpha column filled)
  kOdometryMag,  ///< odometry along the moment, no fusion: starts at the first fix, then P += D_mx h
};

/// Builds a track with one sample per belt sample from the first fix on. `fixes` must be sorted by
/// the belt sample at which each became available (`available_at`, same length).
std::vector<TrackSample> fuse_track(const std::vector<BeltSample>& belt, const std::vector<MagFix>& fixes,
                                    const std::vector<std::size_t>& available_at, const MagnetOFuseSettings& s,
                                    TrackKind kind);

}  // namespace wf::golden::fusion
