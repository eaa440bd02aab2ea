// termios raw mode, poll()-based timed reads.
#include "host/link/serial_port.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

namespace wf::fw {

namespace {

/// The termios speed constant for a rate in baud.
speed_t to_speed(std::uint32_t baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 921600: return B921600;
    case 1000000: return B1000000;
    case 2000000: return B2000000;
    case 4000000: return B4000000;
    default: throw std::runtime_error("unsupported baud rate " + std::to_string(baud));
  }
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

SerialPort::SerialPort(const std::string& path, std::uint32_t baud) : path_(path) {
  const speed_t speed = to_speed(baud);
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("cannot open " + path + ": " + errno_text());
  termios t{};
  if (::tcgetattr(fd_, &t) != 0) {
    const std::string why = errno_text();
    ::close(fd_);
    throw std::runtime_error(path + " is not a serial port or terminal: " + why);
  }
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  ::cfsetispeed(&t, speed);
  ::cfsetospeed(&t, speed);
  if (::tcsetattr(fd_, TCSANOW, &t) != 0) {
    const std::string why = errno_text();
    ::close(fd_);
    throw std::runtime_error("cannot configure " + path + ": " + why);
  }
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

long SerialPort::read_some(std::span<std::uint8_t> buf, int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms);
  if (r < 0) return errno == EINTR ? 0 : -1;
  if (r == 0) return 0;
  if (p.revents & POLLIN) {
    const ssize_t n = ::read(fd_, buf.data(), buf.size());
    if (n > 0) return static_cast<long>(n);
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
    return -1;  // 0 bytes after POLLIN, or EIO: the other side is gone
  }
  return (p.revents & (POLLHUP | POLLERR | POLLNVAL)) ? -1 : 0;
}

void SerialPort::write_all(std::span<const std::uint8_t> data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd_, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      throw std::runtime_error("write to " + path_ + " failed: " + errno_text());
    }
    done += static_cast<std::size_t>(n);
  }
}

void SerialPort::drain() { ::tcdrain(fd_); }

}  // namespace wf::fw
