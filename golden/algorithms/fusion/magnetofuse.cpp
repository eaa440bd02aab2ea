#include "golden/algorithms/fusion/magnetofuse.hpp"

#include "golden/common/records/units.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wf::golden::fusion {

namespace {
}  // namespace

double dynamic_alpha(const MagnetOFuseSettings& s, double d_mx_counts) {
  if (s.fixed_alpha) return *s.fixed_alpha;
  const double ratio = s.disp_alpha_max > 0.0 ? std::min(std::abs(d_mx_counts) / s.disp_alpha_max, 1.0) : 1.0;
  return s.alpha_min + (s.alpha_max - s.alpha_min) * ratio;
}

double axial_counts(const std::vector<CameraReport>& cameras, int min_squal) {
  int n = 0, sum = 0;
  for (const auto& c : cameras) {
    if (c.squal < min_squal) continue;
    sum += c.dx;
    ++n;
  }
  return n > 0 ? static_cast<double>(sum) / n : 0.0;
}

bool MagnetOFuse::step(double d_mx_counts, const std::optional<MagFix>& fix) {
  if (!started_) {
    if (!fix) return false;
    started_ = true;
    p_m_ = fix->p_m;
    h_ = fix->h;
    alpha_ = 1.0;
    return true;
  }
  if (fix) h_ = fix->h;  // the newest moment is the best direction of this sample's displacement
  const Vec3 predicted = p_m_ + d_mx_counts * s_.dx_coef_cm * units::kMPerCm * h_;  // P_prev + D, eq 5.11-5.12
  alpha_ = fix ? dynamic_alpha(s_, d_mx_counts) : 0.0;
  p_m_ = fix ? Vec3(alpha_ * fix->p_m + (1.0 - alpha_) * predicted) : predicted;
  return true;
}

AgedFix::AgedFix(const std::vector<BeltSample>& belt, const std::vector<MagFix>& fixes,
                 const std::vector<std::size_t>& available_at, const MagnetOFuseSettings& s)
    : belt_(belt), fixes_(fixes), available_at_(available_at), s_(s), m_per_count_(s.dx_coef_cm * units::kMPerCm) {
  if (fixes.size() != available_at.size()) throw std::invalid_argument("fixes/available_at sizes differ");
}

const std::optional<MagFix>& AgedFix::advance(std::size_t k) {
  counts_ = axial_counts(belt_[k].cameras, s_.min_squal);
  if (latest_) latest_->p_m += counts_ * m_per_count_ * latest_->h;
  while (next_ < fixes_.size() && available_at_[next_] <= k) {
    MagFix f = fixes_[next_++];
    if (s_.age_fix_by_odometry) {
      // Odometry of the samples after the fix's time, up to and including this one.
      for (std::size_t j = k + 1; j-- > 0 && belt_[j].t_s > f.t_s;)
        f.p_m += axial_counts(belt_[j].cameras, s_.min_squal) * m_per_count_ * f.h;
    }
    latest_ = f;
  }
  return latest_;
}

std::vector<TrackSample> fuse_track(const std::vector<BeltSample>& belt, const std::vector<MagFix>& fixes,
                                    const std::vector<std::size_t>& available_at, const MagnetOFuseSettings& s,
                                    TrackKind kind) {
  const double m_per_count = s.dx_coef_cm * units::kMPerCm;
  std::vector<TrackSample> out;
  out.reserve(belt.size());
  MagnetOFuse filter(s);
  AgedFix aged(belt, fixes, available_at, s);
  Vec3 odo = Vec3::Zero();  // odometry-mag position
  bool odo_started = false;
  for (std::size_t k = 0; k < belt.size(); ++k) {
    const std::optional<MagFix>& latest = aged.advance(k);
    const double counts = aged.counts();
    if (!latest) continue;  // no position before the first fix
    TrackSample t;
    t.t_s = belt[k].t_s;
    if (kind == TrackKind::kMagnetOFuse) {
      // Fuse every sample with the (aged) latest fix.
      filter.step(counts, latest);
      t.p_m = filter.position();
      t.heading = filter.heading();
      t.alpha = filter.alpha();
    } else {
      // P_0 = the first (aged) fix; then eq 5.11-5.12 along the latest moment, never corrected.
      if (odo_started) {
        odo += counts * m_per_count * latest->h;
      } else {
        odo = latest->p_m;
        odo_started = true;
      }
      t.p_m = odo;
      t.heading = latest->h;
    }
    out.push_back(t);
  }
  return out;
}

}  // namespace wf::golden::fusion
