// SHA-256 against the FIPS 180-4 / NIST example vectors.
#include "golden/common/io/sha256.hpp"

#include "golden/common/io/detail/sha256_compress.hpp"
#include "golden/common/io/format_error.hpp"

#include "tests/io/temp_dir.hpp"

#include <gtest/gtest.h>

namespace wf::golden::io {
namespace {

TEST(Sha256, NistVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, IncrementalEqualsOneShot) {
  std::string data;
  for (int i = 0; i < 1000; ++i) data += static_cast<char>(i * 37 + 11);
  const std::string want = sha256_hex(data);
  for (std::size_t step : {1u, 3u, 63u, 64u, 65u, 500u}) {
    Sha256 h;
    for (std::size_t i = 0; i < data.size(); i += step) h.update(std::string_view(data).substr(i, step));
    EXPECT_EQ(h.hex(), want) << "step " << step;
  }
}

TEST(Sha256, File) {
  wf::test::TempDir dir;
  wf::test::spit(dir / "f", "abc");
  EXPECT_EQ(sha256_file(dir / "f"), sha256_hex("abc"));
  EXPECT_THROW(sha256_file(dir / "missing"), IoError);
}

TEST(Sha256, HardwareRoundsEqualPortable) {
  if (!detail::sha256_hw_available()) GTEST_SKIP() << "no x86 SHA extensions on this CPU";
  std::vector<std::uint8_t> data(64 * 37);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>(i * 131 + (i >> 7));
  detail::Sha256State a = {1, 2, 3, 4, 5, 6, 7, 0xffffffffu};
  detail::Sha256State b = a;
  detail::sha256_compress_portable(a, data.data(), 37);
  detail::sha256_compress_hw(b, data.data(), 37);
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace wf::golden::io
