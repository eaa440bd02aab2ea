// Arc-length parametrized centre lines. Lines, fillet arcs and helices are exact; splines use a
// Gauss-Legendre arc-length table per segment, inverted by Newton steps.
#include "golden/testbed/path.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wf::golden {
namespace {

constexpr int kSplineTableSteps = 64;    // sub-steps per spline segment for the arc-length table
constexpr int kNewtonSteps = 2;          // Newton steps inverting the arc length (quadratic convergence)
constexpr double kMinLength = 1e-9;      // m; shorter legs are degenerate

/// One piece of a piecewise path, starting at arc length s0.
struct Piece {
  enum class Kind { kLine, kArc, kHelix, kSpline } kind = Kind::kLine;
  double s0 = 0.0;
  double len = 0.0;
  Vec3 a = Vec3::Zero();  // line: start; arc/helix: centre; spline: control point P0
  Vec3 u = Vec3::Zero();  // line: direction; arc/helix: from centre to start; spline: P1
  Vec3 v = Vec3::Zero();  // arc/helix: initial tangent direction; spline: P2
  Vec3 w = Vec3::Zero();  // helix: axis; spline: P3
  double radius = 0.0;
  double rise_per_rad = 0.0;   // helix
  double theta_per_m = 0.0;    // arc/helix: angle per arc length
  std::vector<double> table;   // spline: cumulative length at each sub-step
};

Vec3 catmull_rom(const Piece& c, double x) {
  const double x2 = x * x;
  const double x3 = x2 * x;
  return 0.5 * ((2.0 * c.u) + (-c.a + c.v) * x + (2.0 * c.a - 5.0 * c.u + 4.0 * c.v - c.w) * x2 +
                (-c.a + 3.0 * c.u - 3.0 * c.v + c.w) * x3);
}

Vec3 catmull_rom_derivative(const Piece& c, double x) {
  const double x2 = x * x;
  return 0.5 * ((-c.a + c.v) + 2.0 * (2.0 * c.a - 5.0 * c.u + 4.0 * c.v - c.w) * x +
                3.0 * (-c.a + 3.0 * c.u - 3.0 * c.v + c.w) * x2);
}

/// Arc length of a spline piece between parameters x0 and x1 (5-point Gauss-Legendre).
double spline_arc(const Piece& c, double x0, double x1) {
  static constexpr double kNodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                       0.9061798459386640};
  static constexpr double kWeights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                         0.4786286704993665, 0.2369268850561891};
  const double half = 0.5 * (x1 - x0);
  const double mid = 0.5 * (x1 + x0);
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) sum += kWeights[i] * catmull_rom_derivative(c, mid + half * kNodes[i]).norm();
  return sum * half;
}

PathPoint eval_piece(const Piece& c, double ds) {
  PathPoint out;
  switch (c.kind) {
    case Piece::Kind::kLine:
      out.p = c.a + ds * c.u;
      out.t = c.u;
      break;
    case Piece::Kind::kArc:
    case Piece::Kind::kHelix: {
      const double th = ds * c.theta_per_m;
      const double ct = std::cos(th);
      const double st = std::sin(th);
      out.p = c.a + c.radius * (ct * c.u + st * c.v) + (c.rise_per_rad * th) * c.w;
      out.t = (c.radius * (-st * c.u + ct * c.v) + c.rise_per_rad * c.w).normalized();
      break;
    }
    case Piece::Kind::kSpline: {
      const auto it = std::upper_bound(c.table.begin(), c.table.end(), ds);
      const std::size_t j = std::clamp<std::size_t>(static_cast<std::size_t>(it - c.table.begin()), 1,
                                                   c.table.size() - 1);
      const double l0 = c.table[j - 1];
      const double l1 = c.table[j];
      const double x0 = static_cast<double>(j - 1) / kSplineTableSteps;
      const double frac = l1 > l0 ? std::clamp((ds - l0) / (l1 - l0), 0.0, 1.0) : 0.0;
      double x = x0 + frac / kSplineTableSteps;
      // Newton on arc(x0, x) = ds - l0: exact arc-length parametrization, not a piecewise-linear one.
      for (int k = 0; k < kNewtonSteps; ++k) {
        const double speed = catmull_rom_derivative(c, x).norm();
        if (speed <= 0.0) break;
        x -= (spline_arc(c, x0, x) - (ds - l0)) / speed;
      }
      out.p = catmull_rom(c, x);
      out.t = catmull_rom_derivative(c, x).normalized();
      break;
    }
  }
  return out;
}

class PiecewisePath final : public Path {
 public:
  explicit PiecewisePath(std::vector<Piece> pieces) : pieces_(std::move(pieces)) {
    for (auto& p : pieces_) {
      p.s0 = length_;
      length_ += p.len;
    }
    if (pieces_.empty() || length_ < kMinLength) throw std::invalid_argument("path has zero length");
  }
  double length() const override { return length_; }
  PathPoint at(double s) const override {
    s = std::clamp(s, 0.0, length_);
    auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s,
                               [](double x, const Piece& p) { return x < p.s0; });
    const Piece& p = it == pieces_.begin() ? pieces_.front() : *(it - 1);
    return eval_piece(p, std::min(s - p.s0, p.len));
  }

 private:
  std::vector<Piece> pieces_;
  double length_ = 0.0;
};

Piece line_piece(const Vec3& a, const Vec3& b) {
  Piece p;
  p.kind = Piece::Kind::kLine;
  p.a = a;
  p.len = (b - a).norm();
  p.u = p.len > 0.0 ? Vec3((b - a) / p.len) : Vec3::UnitX();
  return p;
}

std::vector<Piece> polyline_pieces(const std::vector<Vec3>& pts, double radius) {
  if (pts.size() < 2) throw std::invalid_argument("polyline needs at least 2 points");
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if ((pts[i] - pts[i - 1]).norm() < kMinLength) throw std::invalid_argument("polyline has repeated points");
  }
  std::vector<Piece> out;
  Vec3 cursor = pts.front();
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    const Vec3 din = (pts[i] - pts[i - 1]).normalized();
    const Vec3 dout = (pts[i + 1] - pts[i]).normalized();
    const double c = std::clamp(din.dot(dout), -1.0, 1.0);
    const double phi = std::acos(c);  // turn angle
    const Vec3 perp = dout - c * din;
    if (phi < 1e-9 || perp.norm() < 1e-12) continue;  // straight through
    if (phi > std::numbers::pi - 1e-6) throw std::invalid_argument("polyline reverses on itself");
    const double half_in = (pts[i] - cursor).norm();
    const double half_out = 0.5 * (pts[i + 1] - pts[i]).norm();
    const double tan_half = std::tan(0.5 * phi);
    const double r = std::min(radius, std::min(half_in, half_out) / tan_half);
    const double tl = r * tan_half;
    const Vec3 arc_start = pts[i] - tl * din;
    out.push_back(line_piece(cursor, arc_start));
    if (r > kMinLength) {
      const Vec3 n = perp.normalized();
      Piece a;
      a.kind = Piece::Kind::kArc;
      a.radius = r;
      a.a = arc_start + r * n;
      a.u = -n;
      a.v = din;
      a.w = Vec3::Zero();
      a.len = r * phi;
      a.theta_per_m = 1.0 / r;
      out.push_back(a);
    }
    cursor = pts[i] + tl * dout;
  }
  out.push_back(line_piece(cursor, pts.back()));
  out.erase(std::remove_if(out.begin(), out.end(), [](const Piece& p) { return p.len < kMinLength; }), out.end());
  return out;
}

std::vector<Piece> spline_pieces(const std::vector<Vec3>& pts) {
  if (pts.size() < 2) throw std::invalid_argument("spline needs at least 2 points");
  std::vector<Vec3> q;
  q.reserve(pts.size() + 2);
  q.push_back(2.0 * pts[0] - pts[1]);
  q.insert(q.end(), pts.begin(), pts.end());
  q.push_back(2.0 * pts.back() - pts[pts.size() - 2]);
  std::vector<Piece> out;
  for (std::size_t i = 1; i + 2 < q.size(); ++i) {
    Piece c;
    c.kind = Piece::Kind::kSpline;
    c.a = q[i - 1];
    c.u = q[i];
    c.v = q[i + 1];
    c.w = q[i + 2];
    c.table.resize(kSplineTableSteps + 1);
    c.table[0] = 0.0;
    for (int j = 1; j <= kSplineTableSteps; ++j) {
      const double x0 = static_cast<double>(j - 1) / kSplineTableSteps;
      const double x1 = static_cast<double>(j) / kSplineTableSteps;
      c.table[static_cast<std::size_t>(j)] = c.table[static_cast<std::size_t>(j - 1)] + spline_arc(c, x0, x1);
    }
    c.len = c.table.back();
    if (c.len < kMinLength) throw std::invalid_argument("spline has repeated points");
    out.push_back(std::move(c));
  }
  return out;
}

Piece helix_piece(const PathSettings& s) {
  const Vec3 w = s.axis.normalized();
  // Any unit vector perpendicular to the axis, then rotated by the start angle.
  const Vec3 ref = std::abs(w.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 e1 = (ref - ref.dot(w) * w).normalized();
  const Vec3 e2 = w.cross(e1);
  Piece h;
  h.kind = Piece::Kind::kHelix;
  h.radius = s.radius_m;
  h.a = s.center_m;
  h.u = std::cos(s.start_angle_rad) * e1 + std::sin(s.start_angle_rad) * e2;
  h.v = w.cross(h.u);
  h.w = w;
  h.rise_per_rad = s.pitch_m / (2.0 * std::numbers::pi);
  const double per_rad = std::sqrt(s.radius_m * s.radius_m + h.rise_per_rad * h.rise_per_rad);
  h.theta_per_m = 1.0 / per_rad;
  h.len = per_rad * 2.0 * std::numbers::pi * s.turns;
  return h;
}

}  // namespace

std::unique_ptr<Path> make_path(const PathSettings& s) {
  switch (s.kind) {
    case PathKind::kLine: {
      if (s.direction.norm() < 1e-12) throw std::invalid_argument("line direction is zero");
      return std::make_unique<PiecewisePath>(
          std::vector<Piece>{line_piece(s.start_m, s.start_m + s.length_m * s.direction.normalized())});
    }
    case PathKind::kPolyline:
      return std::make_unique<PiecewisePath>(polyline_pieces(s.points_m, s.corner_radius_m));
    case PathKind::kHelix:
      if (s.axis.norm() < 1e-12) throw std::invalid_argument("helix axis is zero");
      return std::make_unique<PiecewisePath>(std::vector<Piece>{helix_piece(s)});
    case PathKind::kSpline:
      return std::make_unique<PiecewisePath>(spline_pieces(s.points_m));
  }
  throw std::invalid_argument("unknown path kind");
}

}  // namespace wf::golden
