#pragma once
// The SHA-256 compression function (FIPS 180-4 §6.2.2) over whole 64-byte blocks, portable and, on x86-64
// CPUs with the SHA extensions, with the sha256rnds2/msg1/msg2 instructions (about 5x faster).
#include <array>
#include <cstddef>
#include <cstdint>

namespace wf::golden::io::detail {

/// Hash state a..h.
using Sha256State = std::array<std::uint32_t, 8>;

/// Compresses n consecutive 64-byte blocks into state, in portable C++.
void sha256_compress_portable(Sha256State& state, const std::uint8_t* blocks, std::size_t n);

/// True when this CPU has the x86 SHA extensions (and SSSE3/SSE4.1) so sha256_compress_hw may run.
bool sha256_hw_available();

/// Compresses n blocks with the x86 SHA instructions; only call when sha256_hw_available().
void sha256_compress_hw(Sha256State& state, const std::uint8_t* blocks, std::size_t n);

/// The fastest available compression function (chosen once).
void sha256_compress(Sha256State& state, const std::uint8_t* blocks, std::size_t n);

}  // namespace wf::golden::io::detail
