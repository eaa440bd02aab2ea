#pragma once
// SHA-256 (FIPS 180-4), small and dependency-free, for the checksums in meta.json.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace wf::golden::io {

/// Incremental SHA-256: update() any number of times, then hex() once.
class Sha256 {
 public:
  Sha256();
  /// Feeds bytes.
  void update(const void* data, std::size_t size);
  /// Feeds bytes.
  void update(std::string_view bytes) { update(bytes.data(), bytes.size()); }
  /// Finishes and returns the 32-byte digest; the object must not be updated afterwards.
  std::array<std::uint8_t, 32> digest();
  /// Finishes and returns the digest as 64 lower-case hex characters.
  std::string hex();

 private:
  void block(const std::uint8_t* p);
  std::array<std::uint32_t, 8> h_;
  std::array<std::uint8_t, 64> buf_{};
  std::size_t buf_len_ = 0;
  std::uint64_t total_ = 0;
};

/// SHA-256 of a byte string, lower-case hex.
std::string sha256_hex(std::string_view bytes);

/// SHA-256 of a file's contents, lower-case hex; throws IoError if it cannot be read.
std::string sha256_file(const std::filesystem::path& file);

}  // namespace wf::golden::io
