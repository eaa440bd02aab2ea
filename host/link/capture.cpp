// Capture and replay sessions over a SerialPort.
#include "host/link/capture.hpp"

#include "golden/algorithms/localize/registry.hpp"
#include "host/link/serial_port.hpp"
#include "golden/common/io/atomic_file.hpp"
#include "golden/common/io/belt_csv.hpp"
#include "golden/common/io/run_dir.hpp"

#include <fmt/core.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <fstream>
#include <thread>

namespace wf::fw {

namespace {

/// Poll interval of the capture loop, ms (bounds how late a stop request is noticed).
constexpr int kPollMs = 50;

/// The run's statistics as JSON (capture.json).
nlohmann::json stats_json(const CaptureResult& r) {
  const auto& s = r.stats;
  return {{"reason", r.reason},
          {"rows", r.rows},
          {"filled_rows", r.filled},
          {"samples", s.samples},
          {"total_dx_counts", r.total_dx},
          {"host_link",
           {{"bytes", s.link.bytes},
            {"packets_ok", s.link.packets_ok},
            {"crc_errors", s.link.crc_errors},
            {"cobs_errors", s.link.cobs_errors},
            {"overflows", s.link.overflows},
            {"bad_payload", s.bad_payload},
            {"dropped_samples", s.dropped},
            {"counter_jumps", s.counter_jumps}}},
          {"radio_as_reported_by_belt",
           {{"rx_ok", s.radio.rx_ok},
            {"crc_errors", s.radio.crc_err},
            {"frame_errors", s.radio.frame_err},
            {"lost_frames", s.radio.lost}}},
          {"errors_total", s.errors()}};
}

/// One status line; `rows` counts rows so far, the error counters are as of the last read.
std::string status_line(const CaptureResult& r, std::size_t rows, const golden::LiveLocalizer* loc, double t_s) {
  std::string line = fmt::format("t={:.2f} s rows={} crc={} cobs={} dropped={} radio_lost={}", t_s, rows,
                                 r.stats.link.crc_errors, r.stats.link.cobs_errors, r.stats.dropped,
                                 r.stats.radio.lost);
  if (loc) line += "  " + loc->describe();
  return line;
}

}  // namespace

CaptureResult run_capture(const CaptureOptions& options, std::ostream& log, const std::atomic<bool>* stop) {
  std::unique_ptr<golden::LiveLocalizer> loc;
  if (options.localize) loc = golden::make_live_localizer(*options.localize);
  SerialPort port(options.port, options.baud);
  BeltStreamDecoder dec(options.codec);
  std::vector<golden::BeltSample> rows;
  std::vector<DecodedBelt> batch;
  std::array<std::uint8_t, 4096> buf{};
  CaptureResult r;
  auto last_byte = std::chrono::steady_clock::now();
  for (;;) {
    if (stop && stop->load()) {
      r.reason = "stopped";
      break;
    }
    const long n = port.read_some(buf, kPollMs);
    if (n < 0) {
      r.reason = "hangup";
      break;
    }
    if (n == 0) {
      const std::chrono::duration<double> idle = std::chrono::steady_clock::now() - last_byte;
      if (options.idle_timeout_s > 0 && idle.count() >= options.idle_timeout_s) {
        r.reason = "idle";
        break;
      }
      continue;
    }
    last_byte = std::chrono::steady_clock::now();
    batch.clear();
    dec.push(std::span<const std::uint8_t>(buf.data(), static_cast<std::size_t>(n)), batch);
    bool limit = false;
    for (const auto& d : batch) {
      rows.push_back(d.sample);
      r.filled += d.filled ? 1 : 0;
      r.stats = dec.stats();
      if (loc) loc->update(d.sample);
      if (options.print_every > 0 && rows.size() % options.print_every == 0) {
        fmt::print(log, "{}\n", status_line(r, rows.size(), loc.get(), d.sample.t_s));
      }
      if (options.max_samples > 0 && dec.stats().samples >= options.max_samples) {
        limit = true;
        break;
      }
    }
    if (limit) {
      r.reason = "max-samples";
      break;
    }
  }
  r.stats = dec.stats();
  r.rows = rows.size();
  r.total_dx = dec.total_dx(0);
  std::filesystem::create_directories(options.out_dir);
  if (!rows.empty()) {
    golden::io::write_belt_csv(options.out_dir / "belt.csv", rows);
    golden::io::write_belt_ext_csv(options.out_dir / "belt_ext.csv", rows);
  }
  golden::io::write_file_atomic(options.out_dir / "capture.json", stats_json(r).dump(2) + "\n");
  fmt::print(log, "capture ended ({}): {}\n", r.reason,
             status_line(r, rows.size(), loc.get(), rows.empty() ? 0.0 : rows.back().t_s));
  return r;
}

std::uint64_t run_replay(const ReplayOptions& options, std::ostream& log) {
  golden::io::ReadOptions ro;
  ro.sample_period_s = options.codec.sample_period_s;
  if (options.verify && std::filesystem::exists(options.run_dir / "meta.json")) {
    golden::io::check_run_files(options.run_dir, {"belt.csv", "belt_ext.csv"});
  }
  auto samples = golden::io::read_belt_csv(options.run_dir / "belt.csv", ro);
  if (std::filesystem::exists(options.run_dir / "belt_ext.csv")) {
    golden::io::read_belt_ext_csv(options.run_dir / "belt_ext.csv", samples, ro);
  }
  if (samples.empty()) throw std::runtime_error((options.run_dir / "belt.csv").string() + ": no samples to replay");
  SerialPort port(options.port, options.baud);
  BeltStreamEncoder enc(options.codec);
  const auto start = std::chrono::steady_clock::now();
  std::uint64_t sent = 0;
  for (const auto& s : samples) {
    if (options.speed > 0) {
      const auto due = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(s.t_s / options.speed));
      std::this_thread::sleep_until(due);
    }
    port.write_all(enc.encode(s));
    ++sent;
  }
  port.drain();
  fmt::print(log, "replayed {} samples from {}\n", sent, (options.run_dir / "belt.csv").string());
  return sent;
}

}  // namespace wf::fw
