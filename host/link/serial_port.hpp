#pragma once
// A serial port or pseudo-terminal in raw 8N1 mode (termios), with timed reads.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace wf::fw {

/// Owns one open tty file descriptor; closes it on destruction.
class SerialPort {
 public:
  /// Opens `path` and sets raw mode at `baud` (a standard rate: 9600 ... 4000000). Throws
  /// std::runtime_error naming the path on failure or an unsupported rate.
  SerialPort(const std::string& path, std::uint32_t baud);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  /// Reads what is available within `timeout_ms` (ms). Returns the byte count (0 on timeout), or -1
  /// once the other side has hung up.
  long read_some(std::span<std::uint8_t> buf, int timeout_ms);
  /// Writes every byte (blocking); throws std::runtime_error on failure.
  void write_all(std::span<const std::uint8_t> data);
  /// Waits until everything written has been transmitted.
  void drain();

 private:
  int fd_ = -1;
  std::string path_;
};

}  // namespace wf::fw
