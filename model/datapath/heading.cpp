// Heading from the quaternion; operation sequence: docs/model.md, "heading".
#include "model/datapath/heading.hpp"

#include "model/datapath/cast_sites.hpp"
#include "model/datapath/normalize.hpp"

namespace wf::model {

namespace {

/// Largest |h|^2 = |q|^4 for the normalized quaternion the AHRS hands over (normalize.hpp's bound).
constexpr double kMaxHeadingNorm2 = (1 + kNormalizeMagnitudeBound) * (1 + kNormalizeMagnitudeBound);
// Why the block has no status bit: a component of a vector of length |q|^2 never reaches Heading's limit.
static_assert(kMaxHeadingNorm2 < double(fmts::Heading::info.max_raw()) / double(std::int64_t{1} << fmts::Heading::F),
              "a normalized quaternion's heading could clip: give the heading block a status bit");

}  // namespace

std::array<std::int64_t, 3> HeadingBlock::step(const std::array<std::int64_t, 4>& q, std::int64_t axis) {
  std::uint32_t unreachable_clip = 0;  // the casts' clip report: never set for a normalized q (above)
  const i128 w = q[0], x = q[1], y = q[2], z = q[3];
  // Homogeneous form: the diagonal term is w^2 + x^2 - y^2 - z^2 (not 1 - 2(y^2 + z^2)), so |h| = |q|^2
  // exactly and the heading inherits the quaternion's norm bound. Products are exact in F60; an
  // off-diagonal 2*(...) is the same integer read as F59.
  constexpr int kF = 2 * fmts::Quat::F;
  static_assert(site::HeadingDiag::from_lo == kF && site::HeadingOff::from_lo == kF - 1);
  const i128 ww = w * w, xx = x * x, yy = y * y, zz = z * z;
  std::array<i128, 3> c{};
  int diag = 0;
  switch (axis) {
    case 0:
      c = {ww + xx - yy - zz, x * y + w * z, x * z - w * y};
      diag = 0;
      break;
    case 1:
      c = {x * y - w * z, ww - xx + yy - zz, y * z + w * x};
      diag = 1;
      break;
    default:
      c = {x * z + w * y, y * z - w * x, ww - xx - yy + zz};
      diag = 2;
      break;
  }
  std::array<std::int64_t, 3> h{};
  for (int i = 0; i < 3; ++i) {
    h[i] = i == diag ? site::HeadingDiag::apply(c[i], unreachable_clip, 0)
                     : site::HeadingOff::apply(c[i], unreachable_clip, 0);
  }
  return h;
}

}  // namespace wf::model
