#include "golden/algorithms/fusion/methods.hpp"

namespace wf::golden::fusion {

MagFix mag_fix(const magnetic::MagneticFix& fix) { return MagFix{fix.t_s, fix.pose.p_m, fix.pose.h}; }

void fixes_for_fusion(const std::vector<magnetic::MagneticFix>& fixes, std::vector<MagFix>* out,
                      std::vector<std::size_t>* available_at) {
  out->clear();
  available_at->clear();
  for (const auto& f : fixes) {
    out->push_back(mag_fix(f));
    available_at->push_back(f.last_sample);
  }
}

std::vector<TrackSample> localize_method2(const std::vector<BeltSample>& belt, const Method2Settings& s, Method2 method,
                                          std::vector<std::string>* warnings, magnetic::TrackerStats* stats) {
  const auto fixes = magnetic::localize_magnetic(belt, s.magnetic, warnings, stats);
  if (method == Method2::kMagnetic) return magnetic::fixes_to_track(fixes);
  std::vector<MagFix> mf;
  std::vector<std::size_t> at;
  fixes_for_fusion(fixes, &mf, &at);
  return fuse_track(belt, mf, at, s.fusion, method == Method2::kMagnetOFuse ? TrackKind::kMagnetOFuse : TrackKind::kOdometryMag);
}

}  // namespace wf::golden::fusion
