// The top of the datapath: block order and status collection.
#include "model/datapath/datapath.hpp"

namespace wf::model {

Datapath::Datapath() {
  derive();
  reset_state();
}

void Datapath::derive() {
  flow_s_ = FlowSettings::from(regs_);
  calib_s_ = CalibSettings::from(regs_);
  ahrs_s_ = AhrsSettings::from(regs_);
  fusion_s_ = FusionSettings::from(regs_);
  heading_axis_ = regs_.get(Reg::HeadingAxis);
}

bool Datapath::write_reg(Reg r, std::int64_t raw) {
  const bool clamped = regs_.write(r, raw);
  if (clamped) status_ |= sticky::RegClamp;
  derive();
  return clamped;
}

void Datapath::load_regs(const std::array<std::int64_t, kRegCount>& raw) {
  for (int k = 0; k < kRegCount; ++k) {
    if (regs_.write(static_cast<Reg>(k), raw[k])) status_ |= sticky::RegClamp;
  }
  derive();
}

void Datapath::reset_state() {
  flow_.reset();
  ahrs_.reset(ahrs_s_);
  fusion_.reset(fusion_s_);
}

ChipOutput Datapath::step(const ChipInput& in) {
  ChipOutput out;
  const CalibOut cal = CalibBlock::step(in.accel, in.gyro, in.mag, calib_s_, status_);
  ahrs_.step(cal.gyro, cal.acc, cal.mag, ahrs_s_, status_);
  // flow_accum does not depend on the attitude: stepping it before heading (docs/model.md's order is
  // calib, ahrs, heading, flow_accum, fusion; the results are the same) lets the CPU run it while the
  // quaternion's normalization, at the end of ahrs, is still in flight.
  const FlowOut fl = flow_.step(in.cam, flow_s_, status_);
  out.quat = ahrs_.quat();
  out.heading = HeadingBlock::step(out.quat, heading_axis_);
  out.d_mx = fl.d_mx;
  out.dist = fl.dist;
  const FusionOut fu = fusion_.step(fl.d_mx, out.heading, in, fusion_s_, status_);
  out.pos = fu.pos;
  out.alpha = fu.alpha;
  std::uint32_t flags = ahrs_.flags();
  if (fu.fix_used) flags |= live::FixUsed;
  if (fu.have_direction) flags |= live::HaveDirection;
  out.status = status_;
  out.flags = flags;
  return out;
}

}  // namespace wf::model
