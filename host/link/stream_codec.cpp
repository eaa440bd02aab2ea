// Belt stream decoding and encoding on the host.
#include "host/link/stream_codec.hpp"
#include "golden/common/records/units.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wf::fw {

namespace {

/// Counter steps above this are treated as a restart, not motion (half the 16-bit range).
constexpr std::int32_t kMaxTrustedStep = 1 << 15;

/// Raw code nearest to a field value, saturated to int16.
std::int16_t to_code(double value, double per_lsb) {
  const double c = std::round(value / per_lsb);
  return static_cast<std::int16_t>(std::clamp(c, -32768.0, 32767.0));
}

}  // namespace

std::uint64_t LinkStats::errors() const {
  return std::uint64_t{link.crc_errors} + link.cobs_errors + link.overflows + bad_payload + dropped +
         counter_jumps + radio.crc_err + radio.frame_err + radio.lost;
}

void CounterTracker::observe(std::uint16_t cumulative, bool from_boot) {
  if (!have_) {
    have_ = true;
    last_ = from_boot ? 0 : cumulative;
  }
  const auto step = static_cast<std::int16_t>(static_cast<std::uint16_t>(cumulative - last_));
  last_ = cumulative;
  pending_ += step;
  total_ += step;
}

void CounterTracker::add(std::int8_t counts) {
  pending_ += counts;
  total_ += counts;
}

std::int8_t CounterTracker::take() {
  const std::int32_t v = std::clamp<std::int32_t>(pending_, -127, 127);
  pending_ -= v;
  return static_cast<std::int8_t>(v);
}

BeltStreamDecoder::BeltStreamDecoder(CodecSettings settings)
    : settings_(settings), buf_(WF_COBS_MAX_ENCODED(WF_BELT_MAX_PAYLOAD + WF_LINK_CRC_BYTES) + 16) {
  wf_link_rx_init(&rx_, buf_.data(), static_cast<std::uint16_t>(buf_.size()));
}

void BeltStreamDecoder::push(std::span<const std::uint8_t> bytes, std::vector<DecodedBelt>& out) {
  for (std::uint8_t b : bytes) {
    const std::uint16_t n = wf_link_rx_push(&rx_, b);
    if (n > 0) on_payload(n, out);
  }
  stats_.link = rx_.count;
}

const LinkStats& BeltStreamDecoder::stats() const { return stats_; }

std::int64_t BeltStreamDecoder::total_dx(std::size_t camera) const { return dx_.at(camera).total(); }

void BeltStreamDecoder::on_payload(std::uint16_t n, std::vector<DecodedBelt>& out) {
  DecodedBelt d;
  if (wf_belt_unpack(buf_.data(), n, &d.frame) != WF_FRAME_OK) {
    ++stats_.bad_payload;
    return;
  }
  ++stats_.samples;
  std::uint16_t gap = 0;
  if (have_seq_) gap = static_cast<std::uint16_t>(d.frame.seq - last_seq_ - 1u);
  stats_.dropped += gap;
  if (gap > 0 && gap <= settings_.max_fill && last_) {
    // Keep rows on the sample grid: repeat the last field, counts wait for the next real sample.
    for (std::uint16_t g = 0; g < gap; ++g) {
      DecodedBelt f = *last_;
      f.filled = true;
      f.sample.t_s = last_->sample.t_s + (g + 1) * settings_.sample_period_s;
      for (auto& cam : f.sample.cameras) cam.dx = cam.dy = 0;
      out.push_back(std::move(f));
    }
  }
  have_seq_ = true;
  last_seq_ = d.frame.seq;
  stats_.radio = d.frame.radio;

  wf_capsule_frame cap;
  if (d.frame.capsule_len > 0 &&
      wf_capsule_unpack(d.frame.capsule_payload, d.frame.capsule_len, &cap) == WF_FRAME_OK) {
    d.capsule = cap;
    const bool fresh = (d.frame.flags & WF_BELT_FLAG_CAPSULE_FRESH) != 0;
    for (std::size_t c = 0; c < WF_MAX_CAMERAS; ++c) {
      if (cap.version >= 1 && c < cap.ncam) {
        const bool from_boot = settings_.counters_from_boot;
        const std::int32_t before = dx_[c].pending();
        dx_[c].observe(cap.cum_dx[c], from_boot);
        dy_[c].observe(cap.cum_dy[c], from_boot);
        if (std::abs(dx_[c].pending() - before) >= kMaxTrustedStep) ++stats_.counter_jumps;
        squal_[c] = cap.squal[c];
      } else if (cap.version == 0 && fresh) {
        // Thesis frame without counters: the per-frame counts are all there is.
        dx_[c].add(cap.dx[c]);
        dy_[c].add(cap.dy[c]);
        squal_[c] = 255;
      }
    }
  }

  d.sample.t_s = static_cast<double>(stats_.samples - 1 + stats_.dropped) * settings_.sample_period_s;
  d.sample.b_T.resize(d.frame.nmag);
  for (std::size_t m = 0; m < d.frame.nmag; ++m) {
    d.sample.b_T[m] = golden::Vec3(d.frame.mag[m][0], d.frame.mag[m][1], d.frame.mag[m][2]) *
                      settings_.mag_T_per_lsb;
  }
  d.sample.cameras.resize(settings_.cameras);
  for (std::size_t c = 0; c < settings_.cameras && c < WF_MAX_CAMERAS; ++c) {
    d.sample.cameras[c].dx = dx_[c].take();
    d.sample.cameras[c].dy = dy_[c].take();
    d.sample.cameras[c].squal = squal_[c];
  }
  last_ = d;
  out.push_back(std::move(d));
}

BeltStreamEncoder::BeltStreamEncoder(CodecSettings settings) : settings_(settings) {}

std::vector<std::uint8_t> BeltStreamEncoder::encode(const golden::BeltSample& s) {
  wf_belt_frame f{};
  f.version = WF_BELT_VERSION;
  f.seq = seq_++;
  f.time_ms = static_cast<std::uint32_t>(std::llround(s.t_s * golden::units::kMsPerS));
  f.nmag = static_cast<std::uint8_t>(std::min<std::size_t>(s.b_T.size(), WF_MAX_MAGS));
  for (std::size_t m = 0; m < f.nmag; ++m) {
    for (int k = 0; k < 3; ++k) f.mag[m][k] = to_code(s.b_T[m][k], settings_.mag_T_per_lsb);
  }
  wf_capsule_frame c{};
  c.version = WF_CAPSULE_VERSION;
  c.seq = capsule_seq_++;
  c.flags = WF_CAPSULE_FLAG_MOTION;
  c.timer = static_cast<std::uint16_t>(f.time_ms);
  c.ncam = static_cast<std::uint8_t>(std::clamp<std::size_t>(s.cameras.size(), 1, WF_MAX_CAMERAS));
  for (std::size_t k = 0; k < c.ncam && k < s.cameras.size(); ++k) {
    cum_dx_[k] = static_cast<std::uint16_t>(cum_dx_[k] + static_cast<std::uint16_t>(s.cameras[k].dx));
    cum_dy_[k] = static_cast<std::uint16_t>(cum_dy_[k] + static_cast<std::uint16_t>(s.cameras[k].dy));
    c.dx[k] = s.cameras[k].dx;
    c.dy[k] = s.cameras[k].dy;
    c.cum_dx[k] = cum_dx_[k];
    c.cum_dy[k] = cum_dy_[k];
    c.squal[k] = s.cameras[k].squal;
  }
  f.flags = WF_BELT_FLAG_CAPSULE_FRESH | WF_BELT_FLAG_CAPSULE_VALID;
  f.capsule_len = static_cast<std::uint8_t>(wf_capsule_pack(&c, f.capsule_payload, sizeof f.capsule_payload));
  std::uint8_t payload[WF_BELT_MAX_PAYLOAD];
  const std::size_t n = wf_belt_pack(&f, payload, sizeof payload);
  std::vector<std::uint8_t> wire(WF_LINK_MAX_WIRE(WF_BELT_MAX_PAYLOAD));
  wire.resize(wf_link_encode(payload, n, wire.data(), wire.size()));
  return wire;
}

}  // namespace wf::fw
