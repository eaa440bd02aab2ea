// Compiling motion segments into smooth rest-to-rest moves with raised-cosine speed ramps.
#include "golden/testbed/motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wf::golden {
namespace {

constexpr double kMinMove = 1e-9;  // m; shorter moves are dropped

/// Builder that appends moves and rests on a running clock and arc position.
struct Builder {
  std::vector<Move>& moves;
  double t = 0.0;
  double s = 0.0;
  double s_min = 0.0;
  double s_max = 0.0;

  void move(double ds, double speed, double ramp) {
    const double target = std::clamp(s + ds, s_min, s_max);
    ds = target - s;
    if (std::abs(ds) < kMinMove || speed <= 0.0) return;
    const Move& m = moves.emplace_back(t, s, ds, speed, ramp);
    t += m.duration;
    s = target;
  }
  void rest(double dt) { t += std::max(dt, 0.0); }
  /// One move of `ds` at the segment's speed and ramp, then the segment's rest.
  void step(double ds, const MotionSegment& seg) {
    move(ds, seg.speed_mps, seg.ramp_s);
    rest(seg.rest_s);
  }
};

}  // namespace

Move::Move(double t0_s, double s0_m, double ds_m, double speed_mps, double ramp_s)
    : t0(t0_s), duration(0.0), s0(s0_m), ds(ds_m), v(speed_mps), ramp(std::max(ramp_s, 0.0)) {
  if (ramp > 0.0 && std::abs(ds) < v * ramp) v = std::abs(ds) / ramp;  // never reaches cruise
  duration = std::abs(ds) / v + ramp;
}

double move_offset(const Move& m, double tau) {
  tau = std::clamp(tau, 0.0, m.duration);
  const double d = std::abs(m.ds);
  const double r = m.ramp;
  double u = 0.0;
  if (r <= 0.0) {
    u = m.v * tau;
  } else {
    // Raised-cosine ramp: v(tau) = V (1 - cos(pi tau / r)) / 2, integrated.
    const auto ramp_dist = [&](double x) { return m.v * (0.5 * x - r / (2.0 * std::numbers::pi) * std::sin(std::numbers::pi * x / r)); };
    if (tau <= r) {
      u = ramp_dist(tau);
    } else if (tau >= m.duration - r) {
      u = d - ramp_dist(m.duration - tau);
    } else {
      u = 0.5 * m.v * r + m.v * (tau - r);
    }
  }
  u = std::clamp(u, 0.0, d);
  return m.ds < 0.0 ? -u : u;
}

ArcMotion::ArcMotion(const std::vector<MotionSegment>& segments, double s_start, double path_length,
                     double roll0_rad, Rng& rng)
    : s_start_(s_start) {
  Builder b{moves_, 0.0, s_start, 0.0, path_length};
  double roll = roll0_rad;
  for (const auto& seg : segments) {
    const double t_begin = b.t;
    switch (seg.kind) {
      case MotionKind::kStationary:
        b.rest(seg.duration_s);
        break;
      case MotionKind::kConstant:
        b.step(seg.distance_m, seg);
        break;
      case MotionKind::kPeristalsis:
        for (int c = 0; c < seg.cycles; ++c) {
          b.step(seg.distance_m, seg);
          b.step(-seg.back_m, seg);
        }
        break;
      case MotionKind::kSurge:
        for (int c = 0; c < seg.cycles; ++c) b.step(seg.distance_m, seg);
        break;
      case MotionKind::kScripted: {
        if (seg.times_s.size() != seg.arc_m.size() || seg.times_s.empty()) {
          throw std::invalid_argument("scripted motion needs times_s and arc_m of equal, non-zero length");
        }
        const double s_base = b.s;
        for (std::size_t i = 1; i < seg.times_s.size(); ++i) {
          const double dt = seg.times_s[i] - seg.times_s[i - 1];
          if (dt <= 0.0) throw std::invalid_argument("scripted motion times_s must increase");
          const double ds = s_base + seg.arc_m[i] - b.s;
          // A rest-to-rest raised-cosine move that takes exactly dt: ramp = dt/2, peak 2|ds|/dt.
          const double t_knot = t_begin + seg.times_s[i];
          if (std::abs(ds) >= kMinMove) b.move(ds, 2.0 * std::abs(ds) / dt, 0.5 * dt);
          b.t = t_knot;
        }
        break;
      }
      case MotionKind::kBursts: {
        const double t_end = b.t + seg.duration_s;
        while (b.t < t_end) {
          const BurstSettings& p = seg.bursts;
          b.rest(rng.exponential(p.mean_rest_s));
          if (b.t >= t_end) break;
          const double push = rng.uniform(p.push_m.lo, p.push_m.hi);
          const double speed = rng.uniform(p.speed_mps.lo, p.speed_mps.hi);
          const double back = rng.uniform() < p.back_probability ? p.back_fraction * push : 0.0;
          const double needed = (push + back) / speed + 2.0 * seg.ramp_s;
          if (b.t + needed > t_end) break;
          b.move(push, speed, seg.ramp_s);
          if (back > 0.0) b.move(-back, speed, seg.ramp_s);
        }
        b.t = std::max(b.t, t_end);
        break;
      }
    }
    SegmentSpan span{t_begin, b.t, seg.roll_rate_rad_s, roll, seg.squeeze};
    roll += seg.roll_rate_rad_s * (b.t - t_begin);
    spans_.push_back(span);
  }
  end_time_ = b.t;
  double acc = 0.0;
  for (const auto& m : moves_) {
    travelled_before_.push_back(acc);
    acc += std::abs(m.ds);
  }
  if (spans_.empty()) spans_.push_back(SegmentSpan{0.0, 0.0, 0.0, roll0_rad, false});
}

double ArcMotion::arc(double t) const {
  auto it = std::upper_bound(moves_.begin(), moves_.end(), t, [](double x, const Move& m) { return x < m.t0; });
  if (it == moves_.begin()) return s_start_;
  const Move& m = *(it - 1);
  return m.s0 + move_offset(m, t - m.t0);
}

double ArcMotion::travelled(double t) const {
  auto it = std::upper_bound(moves_.begin(), moves_.end(), t, [](double x, const Move& m) { return x < m.t0; });
  if (it == moves_.begin()) return 0.0;
  const auto i = static_cast<std::size_t>(it - moves_.begin()) - 1;
  return travelled_before_[i] + std::abs(move_offset(moves_[i], t - moves_[i].t0));
}

const SegmentSpan* ArcMotion::span_at(double t) const {
  auto it = std::upper_bound(spans_.begin(), spans_.end(), t, [](double x, const SegmentSpan& s) { return x < s.t0; });
  if (it == spans_.begin()) return &spans_.front();
  return &*(it - 1);
}

double ArcMotion::roll(double t) const {
  const SegmentSpan* s = span_at(t);
  const double dt = std::clamp(t - s->t0, 0.0, std::max(s->t1 - s->t0, 0.0));
  return s->roll0_rad + s->roll_rate_rad_s * dt;
}

bool ArcMotion::squeezed(double t) const {
  const SegmentSpan* s = span_at(t);
  return s->squeeze && t <= s->t1;
}

}  // namespace wf::golden
