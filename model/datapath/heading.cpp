// Heading from the quaternion; operation sequence: docs/model.md, "heading".
#include "model/datapath/heading.hpp"

#include "model/datapath/cast_sites.hpp"

namespace wf::model {

std::array<std::int64_t, 3> HeadingBlock::step(const std::array<std::int64_t, 4>& q, std::int64_t axis,
                                               std::uint32_t& status_out) {
  // Clips collect in a local word (a register) and reach the caller's sticky status once, at the end.
  std::uint32_t status = 0;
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
    h[i] = i == diag ? site::HeadingDiag::apply(c[i], status, sticky::SatHeading)
                     : site::HeadingOff::apply(c[i], status, sticky::SatHeading);
  }
  status_out |= status;
  return h;
}

}  // namespace wf::model
