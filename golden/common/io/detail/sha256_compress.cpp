// SHA-256 compression: the FIPS 180-4 round function, and the same rounds on the x86 SHA extensions.
#include "golden/common/io/detail/sha256_compress.hpp"

#if defined(__x86_64__)
#include <cpuid.h>
#include <immintrin.h>
#endif

namespace wf::golden::io::detail {
namespace {

// FIPS 180-4 §4.2.2: first 32 bits of the fractional parts of the cube roots of the first 64 primes.
alignas(16) constexpr std::array<std::uint32_t, 64> kRound = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

constexpr std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

constexpr std::size_t kBlock = 64;

}  // namespace

void sha256_compress_portable(Sha256State& state, const std::uint8_t* blocks, std::size_t n) {
  for (std::size_t b = 0; b < n; ++b, blocks += kBlock) {
    const std::uint8_t* p = blocks;
    std::array<std::uint32_t, 64> w{};
    for (std::size_t i = 0; i < 16; ++i) {
      w[i] = (std::uint32_t{p[4 * i]} << 24) | (std::uint32_t{p[4 * i + 1]} << 16) |
             (std::uint32_t{p[4 * i + 2]} << 8) | std::uint32_t{p[4 * i + 3]};
    }
    for (std::size_t i = 16; i < 64; ++i) {
      const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    std::uint32_t a = state[0], bb = state[1], c = state[2], d = state[3];
    std::uint32_t e = state[4], f = state[5], g = state[6], h = state[7];
    for (std::size_t i = 0; i < 64; ++i) {
      const std::uint32_t t1 = h + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + kRound[i] + w[i];
      const std::uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & bb) ^ (a & c) ^ (bb & c));
      h = g;
      g = f;
      f = e;
      e = d + t1;
      d = c;
      c = bb;
      bb = a;
      a = t1 + t2;
    }
    state[0] += a;
    state[1] += bb;
    state[2] += c;
    state[3] += d;
    state[4] += e;
    state[5] += f;
    state[6] += g;
    state[7] += h;
  }
}

#if defined(__x86_64__)

bool sha256_hw_available() {
  constexpr unsigned kSsse3 = 1u << 9;    // CPUID.1:ECX
  constexpr unsigned kSse41 = 1u << 19;   // CPUID.1:ECX
  constexpr unsigned kSha = 1u << 29;     // CPUID.(7,0):EBX
  unsigned a = 0, b = 0, c = 0, d = 0;
  if (__get_cpuid(1, &a, &b, &c, &d) == 0 || (c & kSsse3) == 0 || (c & kSse41) == 0) return false;
  if (__get_cpuid_count(7, 0, &a, &b, &c, &d) == 0) return false;
  return (b & kSha) != 0;
}

// sha256rnds2 does two rounds on the state split as ABEF and CDGH (A in the top 32 bits) with W+K of
// those rounds in the low 64 bits of its third operand; msg1/msg2 compute the message schedule.
__attribute__((target("sha,sse4.1,ssse3"))) void sha256_compress_hw(Sha256State& state, const std::uint8_t* blocks,
                                                                    std::size_t n) {
  const __m128i bswap = _mm_set_epi8(12, 13, 14, 15, 8, 9, 10, 11, 4, 5, 6, 7, 0, 1, 2, 3);
  __m128i abef = _mm_set_epi32(static_cast<int>(state[0]), static_cast<int>(state[1]), static_cast<int>(state[4]),
                               static_cast<int>(state[5]));
  __m128i cdgh = _mm_set_epi32(static_cast<int>(state[2]), static_cast<int>(state[3]), static_cast<int>(state[6]),
                               static_cast<int>(state[7]));
  for (std::size_t b = 0; b < n; ++b, blocks += kBlock) {
    const __m128i abef_in = abef;
    const __m128i cdgh_in = cdgh;
    __m128i m[16];  // NOLINT: a plain array, std::array drops the vector attribute
    for (std::size_t g = 0; g < 4; ++g) {
      const __m128i raw = _mm_loadu_si128(reinterpret_cast<const __m128i*>(blocks + 16 * g));
      m[g] = _mm_shuffle_epi8(raw, bswap);
    }
    for (std::size_t g = 4; g < 16; ++g) {
      const __m128i t = _mm_add_epi32(_mm_sha256msg1_epu32(m[g - 4], m[g - 3]), _mm_alignr_epi8(m[g - 1], m[g - 2], 4));
      m[g] = _mm_sha256msg2_epu32(t, m[g - 1]);
    }
    for (std::size_t g = 0; g < 16; ++g) {
      const __m128i k = _mm_load_si128(reinterpret_cast<const __m128i*>(kRound.data() + 4 * g));
      const __m128i wk = _mm_add_epi32(m[g], k);
      __m128i next = _mm_sha256rnds2_epu32(cdgh, abef, wk);
      cdgh = abef;
      abef = next;
      next = _mm_sha256rnds2_epu32(cdgh, abef, _mm_shuffle_epi32(wk, 0x0E));
      cdgh = abef;
      abef = next;
    }
    abef = _mm_add_epi32(abef, abef_in);
    cdgh = _mm_add_epi32(cdgh, cdgh_in);
  }
  alignas(16) std::array<std::uint32_t, 4> x{};
  alignas(16) std::array<std::uint32_t, 4> y{};
  _mm_store_si128(reinterpret_cast<__m128i*>(x.data()), abef);
  _mm_store_si128(reinterpret_cast<__m128i*>(y.data()), cdgh);
  state = {x[3], x[2], y[3], y[2], x[1], x[0], y[1], y[0]};
}

#else

bool sha256_hw_available() { return false; }

void sha256_compress_hw(Sha256State& state, const std::uint8_t* blocks, std::size_t n) {
  sha256_compress_portable(state, blocks, n);
}

#endif

void sha256_compress(Sha256State& state, const std::uint8_t* blocks, std::size_t n) {
  static const bool hw = sha256_hw_available();
  if (hw) {
    sha256_compress_hw(state, blocks, n);
  } else {
    sha256_compress_portable(state, blocks, n);
  }
}

}  // namespace wf::golden::io::detail
