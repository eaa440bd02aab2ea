// AHRS; operation sequence: docs/model.md, "ahrs". Every product is exact until its cast.
#include "model/datapath/ahrs.hpp"
#include "model/formats/rules.hpp"

#include "model/datapath/normalize.hpp"
#include "model/datapath/cast_sites.hpp"

namespace wf::model {

namespace {

using V3 = std::array<std::int64_t, 3>;
constexpr int kUF = fmts::Unit::F;      // 30
constexpr int kQF = fmts::Quat::F;      // 30
constexpr int kPF = 2 * kUF;            // product of two Unit / Quat values
// Quat, GainDt and Threshold share the Unit LSB (model/formats/rules.hpp).

/// a x b of two Unit vectors, exact in F60, cast to Unit.
V3 cross_unit(const V3& a, const V3& b, std::uint32_t& st) {
  return {site::AhrsUnit::apply(i128{a[1]} * b[2] - i128{a[2]} * b[1], st, sticky::SatAhrs),
          site::AhrsUnit::apply(i128{a[2]} * b[0] - i128{a[0]} * b[2], st, sticky::SatAhrs),
          site::AhrsUnit::apply(i128{a[0]} * b[1] - i128{a[1]} * b[0], st, sticky::SatAhrs)};
}

/// a . b of two Unit vectors, exact in F60.
i128 dot_unit(const V3& a, const V3& b) { return i128{a[0]} * b[0] + i128{a[1]} * b[1] + i128{a[2]} * b[2]; }

/// x-io Feedback(): sensor x reference, normalized when the angle exceeds 90 degrees.
V3 feedback(const V3& sensor, const V3& reference, std::uint32_t& st) {
  const V3 c = cross_unit(sensor, reference, st);
  if (dot_unit(sensor, reference) >= 0) return c;
  const auto n = normalize<3>(c);
  if (n.zero) st |= sticky::ZeroNorm;  // exactly anti-parallel: no defined rotation axis, feedback 0
  return n.v;
}

bool is_zero(const V3& v) { return v[0] == 0 && v[1] == 0 && v[2] == 0; }

/// Rejection and recovery of one sensor (x-io FusionAhrsUpdate); returns true when the sensor is used.
bool accept(const V3& fb, std::int64_t threshold, bool disabled, bool initialising, std::int64_t period,
            std::int64_t& trigger, std::int64_t& timeout, bool& recovered) {
  const i128 mag2 = dot_unit(fb, fb);  // F60
  bool used = false;
  if (initialising || disabled || mag2 <= i128{threshold} * (i128{1} << (kPF - kUF))) {
    used = true;
    trigger -= 9;
  } else {
    trigger += 1;
  }
  recovered = false;
  if (trigger > timeout) {
    timeout = 0;
    recovered = !used;
    used = true;
  } else {
    timeout = period;
  }
  if (trigger < 0) trigger = 0;
  if (trigger > period) trigger = period;
  return used;
}

}  // namespace

AhrsSettings AhrsSettings::from(const RegisterFile& r) {
  return {{r.get(Reg::GyroScaleX), r.get(Reg::GyroScaleY), r.get(Reg::GyroScaleZ)},
          r.get(Reg::GyroRange),
          r.get(Reg::Gain),
          r.get(Reg::GainInit),
          r.get(Reg::GainStep),
          r.get(Reg::AccReject),
          r.get(Reg::MagReject),
          r.get(Reg::RecoveryPeriod)};
}

void AhrsBlock::restart(const AhrsSettings& s) {
  gain_ = s.gain_init;
  initialising_ = true;
  rate_recovery_ = false;
  acc_trigger_ = 0;
  mag_trigger_ = 0;
  acc_timeout_ = s.recovery_period;
  mag_timeout_ = s.recovery_period;
}

void AhrsBlock::reset(const AhrsSettings& s) {
  q_ = {std::int64_t{1} << kQF, 0, 0, 0};
  restart(s);
  flags_ = 0;
}

void AhrsBlock::step(const V3& gyro, const V3& acc, const V3& mag, const AhrsSettings& s, std::uint32_t& status_out) {
  // Clips collect in a local word (a register) and reach the caller's sticky status once, at the end.
  std::uint32_t st = 0;
  // 1. Gyroscope over-range: restart (keeping the attitude) and flag the recovery.
  for (const std::int64_t g : gyro) {
    if (g > s.gyro_range || -g > s.gyro_range) {
      restart(s);
      rate_recovery_ = true;
      st |= sticky::GyroRestart;
      break;
    }
  }
  // 2. Start-up ramp of gain * dt.
  if (initialising_) {
    gain_ = site::AhrsGain::apply(gain_ - s.gain_step, st, sticky::SatAhrs);
    if (gain_ < s.gain || s.gain == 0) {
      gain_ = s.gain;
      initialising_ = false;
      rate_recovery_ = false;
    }
  }
  const bool reject_off = s.gain == 0 || s.recovery_period == 0;  // x-io: rejection disabled
  const i128 w = q_[0], x = q_[1], y = q_[2], z = q_[3];
  const i128 half = i128{1} << (kPF - 1);
  // 3. Half gravity in the sensor frame: third row of R(q) / 2.
  const V3 hg = {site::AhrsUnit::apply(x * z - w * y, st, sticky::SatAhrs),
                 site::AhrsUnit::apply(y * z + w * x, st, sticky::SatAhrs),
                 site::AhrsUnit::apply(w * w - half + z * z, st, sticky::SatAhrs)};
  std::uint32_t fl = 0;
  const bool have_acc = !is_zero(acc);
  const bool have_mag = !is_zero(mag);
  // 5 (first half, needs only hg): half west of R(q) and half gravity x magnetometer.
  V3 hm{}, gm{};
  if (have_mag) {
    hm = {site::AhrsUnit::apply(x * y + w * z, st, sticky::SatAhrs),
          site::AhrsUnit::apply(w * w - half + y * y, st, sticky::SatAhrs),
          site::AhrsUnit::apply(y * z - w * x, st, sticky::SatAhrs)};
    gm = {site::AhrsCrossGM::apply(i128{hg[1]} * mag[2] - i128{hg[2]} * mag[1], st, sticky::SatAhrs),
          site::AhrsCrossGM::apply(i128{hg[2]} * mag[0] - i128{hg[0]} * mag[2], st, sticky::SatAhrs),
          site::AhrsCrossGM::apply(i128{hg[0]} * mag[1] - i128{hg[1]} * mag[0], st, sticky::SatAhrs)};
  }
  // normalize(acc) of step 4 and west = normalize(gm) of step 5 are independent: one call runs both.
  const auto [acc_n, west] = normalize_pair<3>(have_acc ? acc : V3{}, gm);
  // One rejection gate per sensor (x-io's acceleration and magnetic rejection): the feedback counts when
  // the sensor is accepted; its ignored and recovery flags say what happened.
  const auto gated = [&](const V3& fb, std::int64_t threshold, std::int64_t& trigger, std::int64_t& timeout,
                         std::uint32_t ignored_flag, std::uint32_t recovery_flag) {
    bool recovered = false;
    const bool used = accept(fb, threshold, reject_off, initialising_, s.recovery_period, trigger, timeout, recovered);
    if (recovered) fl |= recovery_flag;
    if (!used) return V3{};
    fl &= ~ignored_flag;
    return fb;
  };
  // 4. Accelerometer feedback.
  V3 fb_acc{};
  fl |= live::AccIgnored;
  if (have_acc)
    fb_acc = gated(feedback(acc_n.v, hg, st), s.acc_reject, acc_trigger_, acc_timeout_, live::AccIgnored,
                   live::AccRecovery);
  // 5. Magnetometer feedback: west = normalize(half gravity x mag) against the half west of R(q).
  V3 fb_mag{};
  fl |= live::MagIgnored;
  if (have_mag) {
    if (west.zero) {
      st |= sticky::ZeroNorm;  // magnetometer parallel to gravity: no west, magnetometer ignored
    } else {
      fb_mag = gated(feedback(west.v, hm, st), s.mag_reject, mag_trigger_, mag_timeout_, live::MagIgnored,
                     live::MagRecovery);
    }
  }
  // 6. Half rotation this sample: gyro * (0.5 * scale * dt) + (fb_acc + fb_mag) * (gain * dt), in F60.
  constexpr int kGyroF = fmts::ImuCal::F + fmts::GyroScale::F;  // 48
  // kPF >= kGyroF: a rule of model/formats/rules.hpp.
  V3 th{};
  for (int i = 0; i < 3; ++i) {
    const std::int64_t fb = fb_acc[i] + fb_mag[i];  // two Unit values: 33 bits, exact in int64
    const i128 sum = i128{gyro[i]} * s.gyro_scale[static_cast<std::size_t>(i)] * (i128{1} << (kPF - kGyroF)) + i128{fb} * gain_;
    th[i] = site::AhrsHalfAngle::apply(sum, st, sticky::SatAhrs);
  }
  // 7. q <- q + q (x) (0, theta), exact in F61, cast to Quat; then normalize.
  constexpr int kDqF = kQF + fmts::HalfAngle::F;  // 61
  const i128 tx = th[0], ty = th[1], tz = th[2];
  const std::array<i128, 4> dq = {-x * tx - y * ty - z * tz, w * tx + y * tz - z * ty, w * ty - x * tz + z * tx,
                                  w * tz + x * ty - y * tx};
  std::array<std::int64_t, 4> qu{};
  for (int i = 0; i < 4; ++i) {
    qu[i] = site::AhrsQuat::apply(i128{q_[i]} * (i128{1} << (kDqF - kQF)) + dq[i], st, sticky::SatAhrs);
  }
  const auto nq = normalize<4>(qu);
  if (nq.zero) {
    st |= sticky::ZeroNorm;  // unreachable from a unit q with |theta| < 1; keep the attitude
  } else {
    q_ = nq.v;
  }
  if (initialising_) fl |= live::Initialising;
  if (rate_recovery_) fl |= live::RateRecovery;
  flags_ = fl;
  status_out |= st;
}

}  // namespace wf::model
