#pragma once
// Live capture (belt stream -> run directory, position printed as it goes) and replay (run
// directory -> belt stream), the library behind `wcefuse capture` and `wcefuse replay`.
#include "host/link/stream_codec.hpp"

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

namespace wf::fw {

/// What `wcefuse capture` does.
struct CaptureOptions {
  std::string port;                      ///< serial device or pseudo-terminal path
  std::filesystem::path out_dir;         ///< run directory to write (belt.csv, belt_ext.csv, capture.json)
  std::uint32_t baud = 115200;           ///< line rate, baud (thesis serial_baudrate)
  std::optional<std::string> localize;   ///< live localizer name (golden/algorithms/localize/registry.hpp), if any
  CodecSettings codec{};                 ///< scales, camera count, gap filling
  double idle_timeout_s = 0.0;           ///< stop after this long without a byte, s; 0 = never
  std::uint64_t max_samples = 0;         ///< stop after this many samples; 0 = no limit
  std::uint64_t print_every = 50;        ///< status line every N samples (50 = 1 s); 0 = never
};

/// How a capture ended and what it saw.
struct CaptureResult {
  LinkStats stats;                 ///< every counted error
  std::uint64_t rows = 0;          ///< rows written to belt.csv (samples + filled gaps)
  std::uint64_t filled = 0;        ///< rows standing in for lost samples
  std::int64_t total_dx = 0;       ///< exact camera-0 counts along the axis
  std::string reason;              ///< why it stopped: "hangup", "idle", "max-samples", "stopped"
};

/// Reads the port until hangup, idle timeout, sample limit or `stop`; writes the run directory and
/// prints status lines to `log`. Throws std::runtime_error when the port cannot be opened.
CaptureResult run_capture(const CaptureOptions& options, std::ostream& log,
                          const std::atomic<bool>* stop = nullptr);

/// What `wcefuse replay` does.
struct ReplayOptions {
  std::filesystem::path run_dir;   ///< directory holding belt.csv (and optionally belt_ext.csv)
  std::string port;                ///< serial device or pseudo-terminal path
  std::uint32_t baud = 115200;     ///< line rate, baud
  double speed = 1.0;              ///< 1 = real time (20 ms per sample), 2 = twice as fast, 0 = no pacing
  CodecSettings codec{};           ///< scales (sample period comes from here)
  bool verify = true;              ///< check belt.csv / belt_ext.csv against meta.json when it is present
};

/// Sends every sample of the run as the belt would; returns the number of samples sent.
std::uint64_t run_replay(const ReplayOptions& options, std::ostream& log);

}  // namespace wf::fw
