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
      prev_(static_cast<std::size_t>(n), Vec3::Zero()),
      have_prev_(static_cast<std::size_t>(n), false),
      same_count_(static_cast<std::size_t>(n), 0),
      fault_(static_cast<std::size_t>(n), SensorFault::kNone),
      usable_(static_cast<std::size_t>(n), true),
      warn_count_(static_cast<std::size_t>(n), 0) {}

const std::vector<bool>& SensorHealth::update(const BeltSample& sample, std::size_t index,
                                              std::vector<std::string>* warnings) {
  const std::size_t n = fault_.size();
  // Which sensors changed since the last sample: "stuck" only counts while someone else moves.
  std::vector<bool> changed(n, false);
  int n_changed = 0;
  for (std::size_t i = 0; i < n && i < sample.b_T.size(); ++i) {
    changed[i] = !have_prev_[i] || sample.b_T[i] != prev_[i];
    n_changed += changed[i] ? 1 : 0;
  }
  for (std::size_t i = 0; i < n; ++i) {
    SensorFault f = SensorFault::kNone;
    if (i >= sample.b_T.size() || sample.b_T[i].isZero(0.0)) {
      f = SensorFault::kMissing;
    } else {
      const Vec3& b = sample.b_T[i];
      if (!changed[i] && n_changed > 0) {
        ++same_count_[i];
      } else if (changed[i]) {
        same_count_[i] = 0;
      }
      if (same_count_[i] >= s_.stuck_samples) f = SensorFault::kStuck;
      if (b.cwiseAbs().maxCoeff() >= saturation_T_) f = SensorFault::kSaturated;
      prev_[i] = b;
      have_prev_[i] = true;
    }
    if (f != fault_[i] && warnings != nullptr && warn_count_[i] <= kMaxWarningsPerSensor) {
      ++warn_count_[i];
      std::string msg = "magnetometer " + std::to_string(i) + ": ";
      if (f == SensorFault::kNone) {
        msg += std::string("recovered from ") + fault_name(fault_[i]);
      } else {
        msg += std::string(fault_name(f)) + ", excluded";
        if (f == SensorFault::kSaturated)
          msg += " (|B| axis >= " + std::to_string(saturation_T_ * units::kUtPerT) + " uT)";
      }
      msg += " at belt sample " + std::to_string(index) + " (t = " + std::to_string(sample.t_s) + " s)";
      if (warn_count_[i] > kMaxWarningsPerSensor) msg += "; further changes of this sensor are not reported";
      warnings->push_back(msg);
    }
    fault_[i] = f;
    usable_[i] = f == SensorFault::kNone;
  }
  return usable_;
}

}  // namespace wf::golden::magnetic
