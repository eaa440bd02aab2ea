// Flow accumulation; operation sequence: docs/model.md, "flow_accum".
#include "model/datapath/flow_accum.hpp"
#include "model/formats/rules.hpp"

#include "model/datapath/cast_sites.hpp"

namespace wf::model {

FlowSettings FlowSettings::from(const RegisterFile& r) {
  return {r.get(Reg::SqualMin), r.get(Reg::CamMask), r.get(Reg::DxCoefR)};
}

FlowOut FlowAccum::step(const std::array<CameraIn, kCameras>& cams, const FlowSettings& s, std::uint32_t& status_out) {
  // Clips collect in a local word (a register) and reach the caller's sticky status once, at the end.
  std::uint32_t status = 0;
  FlowOut out;
  std::int64_t sum = 0;  // CountSum: |sum| <= 4 * 128, exact
  for (int c = 0; c < kCameras; ++c) {
    if (((s.cam_mask >> c) & 1) != 0 && cams[c].squal >= s.squal_min) {
      sum += cams[c].dx;
      ++out.n_contact;
    }
  }
  if (out.n_contact > 0) {
    // D_mx = (sum * (1/n)) * dx_coef: the mean in CountMean (never clips: |mean| <= 128), then metres.
    const std::int64_t mean = site::FlowMean::apply(sum * kRecip[out.n_contact], status, sticky::SatFlow);
    out.d_mx = site::FlowDmx::apply(mean * s.dx_coef, status, sticky::SatFlow);
  }
  const std::int64_t mag = out.d_mx < 0 ? -out.d_mx : out.d_mx;
  constexpr int kAlign = fmts::Dmx::F - fmts::Dist::F;  // Dmx has the finer LSB
  // kAlign >= 0: a rule of model/formats/rules.hpp.
  dist_ = site::FlowDist::apply(dist_ * (std::int64_t{1} << kAlign) + mag, status, sticky::SatFlow);
  out.dist = dist_;
  status_out |= status;
  return out;
}

}  // namespace wf::model
