#include "golden/algorithms/magnetic/health.hpp"
#include "golden/common/records/units.hpp"

#include <cmath>
#include <string>

namespace wf::golden::magnetic {

namespace {
constexpr std::size_t kHeaderLines = 1;  // belt.csv: one header line, then one line per sample
constexpr int kMaxWarningsPerSensor = 5;  // a flapping sensor must not flood the log
}  // namespace

const char* fault_name(SensorFault f) {
  switch (f) {
    case SensorFault::kNone: return "healthy";
    case SensorFault::kMissing: return "missing";
    case SensorFault::kStuck: return "stuck";
    case SensorFault::kSaturated: return "saturated";
  }
  return "unknown";
}

void check_finite(const BeltSample& sample, std::size_t sample_index) {
  auto fail = [&](const std::string& what) {
    throw NonFiniteInput("belt sample " + std::to_string(sample_index) + " (belt.csv line " +
                         std::to_string(sample_index + kHeaderLines + 1) + "): " + what + " is not finite");
  };
  if (!std::isfinite(sample.t_s)) fail("time");
  for (std::size_t i = 0; i < sample.b_T.size(); ++i)
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(sample.b_T[i](a)))
        fail("mag_" + std::to_string(i) + "_" + std::string(1, static_cast<char>('x' + a)));
}

SensorHealth::SensorHealth(int n, double full_scale_T, const HealthSettings& s)
    : s_(s),
      saturation_T_(full_scale_T * s.saturation_fraction),
      track_(static_cast<std::size_t>(n)),
      usable_(static_cast<std::size_t>(n), true) {}

const std::vector<bool>& SensorHealth::update(const BeltSample& sample, std::size_t index,
                                              std::vector<std::string>* warnings) {
  const std::size_t n = track_.size();
  // Which sensors changed since the last sample: "stuck" only counts while someone else moves.
  std::vector<bool> changed(n, false);
  int n_changed = 0;
  for (std::size_t i = 0; i < n && i < sample.b_T.size(); ++i) {
    changed[i] = !track_[i].have_prev || sample.b_T[i] != track_[i].prev;
    n_changed += changed[i] ? 1 : 0;
  }
  for (std::size_t i = 0; i < n; ++i) {
    Track& t = track_[i];
    SensorFault f = SensorFault::kNone;
    if (i >= sample.b_T.size() || sample.b_T[i].isZero(0.0)) {
      f = SensorFault::kMissing;
    } else {
      const Vec3& b = sample.b_T[i];
      if (!changed[i] && n_changed > 0) {
        ++t.same_count;
      } else if (changed[i]) {
        t.same_count = 0;
      }
      if (t.same_count >= s_.stuck_samples) f = SensorFault::kStuck;
      if (b.cwiseAbs().maxCoeff() >= saturation_T_) f = SensorFault::kSaturated;
      t.prev = b;
      t.have_prev = true;
    }
    if (f != t.fault && warnings != nullptr && t.warn_count <= kMaxWarningsPerSensor) {
      ++t.warn_count;
      std::string msg = "magnetometer " + std::to_string(i) + ": ";
      if (f == SensorFault::kNone) {
        msg += std::string("recovered from ") + fault_name(t.fault);
      } else {
        msg += std::string(fault_name(f)) + ", excluded";
        if (f == SensorFault::kSaturated)
          msg += " (|B| axis >= " + std::to_string(saturation_T_ * units::kUtPerT) + " uT)";
      }
      msg += " at belt sample " + std::to_string(index) + " (t = " + std::to_string(sample.t_s) + " s)";
      if (t.warn_count > kMaxWarningsPerSensor) msg += "; further changes of this sensor are not reported";
      warnings->push_back(msg);
    }
    t.fault = f;
    usable_[i] = f == SensorFault::kNone;
  }
  return usable_;
}

}  // namespace wf::golden::magnetic
