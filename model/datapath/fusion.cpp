// Complementary fusion; operation sequence: docs/model.md, "fusion".
#include "model/datapath/fusion.hpp"
#include "model/formats/rules.hpp"

#include "model/datapath/normalize.hpp"
#include "model/datapath/cast_sites.hpp"

namespace wf::model {

namespace {
constexpr int kPosF = fmts::Pos::F;
constexpr int kFixShift = kPosF - fmts::FixPos::F;  // FixPos -> Pos is an exact left shift
// kFixShift >= 0: a rule of model/formats/rules.hpp.
}  // namespace

FusionSettings FusionSettings::from(const RegisterFile& r) {
  return {r.get(Reg::DirSource),   r.get(Reg::FuseEnable), r.get(Reg::AlphaMin),
          r.get(Reg::AlphaMax),    r.get(Reg::AlphaSlopeR),
          {r.get(Reg::StartX), r.get(Reg::StartY), r.get(Reg::StartZ)}};
}

void FusionBlock::reset(const FusionSettings& s) {
  for (int i = 0; i < 3; ++i) pos_[i] = s.start[i] * (std::int64_t{1} << kFixShift);
  dir_ = {};
  have_dir_ = false;
  have_fix_ = false;
}

FusionOut FusionBlock::step(std::int64_t d_mx, const std::array<std::int64_t, 3>& heading, const ChipInput& in,
                            const FusionSettings& s, std::uint32_t& status_out) {
  // Clips collect in a local word (a register) and reach the caller's sticky status once, at the end.
  std::uint32_t status = 0;
  FusionOut out;
  const bool fix = in.fix_valid != 0;
  // 1. Latch the host moment direction.
  if (fix) {
    const auto n = normalize<3>(in.fix_moment);
    if (n.zero) {
      status |= sticky::ZeroNorm;
    } else {
      dir_ = n.v;
      have_dir_ = true;
    }
  }
  // 2. Direction of travel and step D = D_mx * dir (eq 3.5 / 5.11).
  const std::array<std::int64_t, 3> zero{};
  const std::array<std::int64_t, 3>& dir = s.dir_source == 0 ? heading : (have_dir_ ? dir_ : zero);
  std::array<std::int64_t, 3> pred{};
  for (int i = 0; i < 3; ++i) {
    const std::int64_t d = site::FusionStep::apply(d_mx * dir[i], status, sticky::SatFusion);
    pred[i] = site::FusionPred::apply(pos_[i] + d, status, sticky::SatFusion);  // P_prev + D (eq 3.6)
  }
  // 3. alpha = min(alpha_min + slope * |D_mx|, alpha_max).
  const std::int64_t mag = d_mx < 0 ? -d_mx : d_mx;
  const std::int64_t ramp = site::FusionRamp::apply(i128{s.alpha_slope} * mag, status, sticky::SatFusion);
  std::int64_t alpha = site::FusionAlpha::apply(s.alpha_min + ramp, status, sticky::SatFusion);
  if (alpha > s.alpha_max) alpha = s.alpha_max;
  // 4. The first valid fix (modes 1, 2) is the position; mode 1 then fuses: P = pred + alpha*(P_mag - pred).
  const bool take_first = s.fuse_mode != 0 && fix && !have_fix_;
  const bool fuse = s.fuse_mode == 1 && fix && have_fix_;
  if (take_first) {
    for (int i = 0; i < 3; ++i) pos_[i] = in.fix_pos[i] * (std::int64_t{1} << kFixShift);
    have_fix_ = true;
    out.alpha = std::int64_t{1} << fmts::Alpha::F;
    out.fix_used = true;
  } else if (fuse) {
    for (int i = 0; i < 3; ++i) {
      const std::int64_t p_mag = in.fix_pos[i] * (std::int64_t{1} << kFixShift);
      const std::int64_t innov = site::FusionInnov::apply(p_mag - pred[i], status, sticky::SatFusion);
      constexpr int kProdF = fmts::Alpha::F + fmts::Innov::F;
      const i128 sum = i128{pred[i]} * (i128{1} << (kProdF - kPosF)) + i128{alpha} * innov;
      pos_[i] = site::FusionFuse::apply(sum, status, sticky::SatFusion);
    }
    out.alpha = alpha;
    out.fix_used = true;
  } else {
    pos_ = pred;
  }
  out.pos = pos_;
  out.have_direction = have_dir_;
  status_out |= status;
  return out;
}

}  // namespace wf::model
