// Readers fed truncated, garbled, non-numeric, NaN, out-of-range and oversized input fail cleanly with
// a FormatError that names the line and the column; random mutations never crash them.
#include "golden/common/io/belt_csv.hpp"
#include "golden/common/io/capsule_csv.hpp"
#include "golden/common/io/detail/csv_reader.hpp"
#include "golden/common/io/format_error.hpp"
#include "golden/common/io/track_csv.hpp"
#include "golden/common/io/truth_csv.hpp"
#include "tests/io/temp_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace wf::golden::io {
namespace {

const std::string kBeltHead = "mag_0_x,mag_0_y,mag_0_z,optic_0_dx,optic_0_dy\n";
const std::string kBeltRow = "1.5,-2,3,4,5\n";
const std::string kCapsuleHead =
    "timer_hi,timer_lo,optic_0_dy,optic_0_dx,accel_x,accel_y,accel_z,gyro_x,gyro_y,gyro_z,mag_x,mag_y,mag_z\n";
const std::string kCapsuleRow = "1,2,0,7,0.1,-9.8,0.2,0.01,0,-0.01,20,0,-40\n";
const std::string kCapsuleRow2 = "1,22,0,7,0.1,-9.8,0.2,0.01,0,-0.01,20,0,-40\n";  // 20 ticks later

struct Case {
  std::string name;
  std::string text;
  std::size_t line;    // expected FormatError line
  std::string column;  // expected column ("" = whole row or file)
};

using Reader = std::function<void(const std::filesystem::path&, const ReadOptions&)>;

void expect_error(const Reader& read, const Case& c, const ReadOptions& opt = {}) {
  wf::test::TempDir dir;
  wf::test::spit(dir / "f.csv", c.text);
  try {
    read(dir / "f.csv", opt);
    ADD_FAILURE() << c.name << ": accepted";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.line(), c.line) << c.name << ": " << e.what();
    EXPECT_EQ(e.column(), c.column) << c.name << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find("f.csv"), std::string::npos) << c.name;
  }
}

/// `row` (a data line of the file whose header line is `head`) with the field under `column` set to `value`.
std::string with_field(const std::string& head, const std::string& row, const std::string& column,
                       const std::string& value) {
  const auto split = [](const std::string& line) {
    std::vector<std::string> out(1);
    for (char ch : line.substr(0, line.find('\n'))) {
      if (ch == ',') {
        out.emplace_back();
      } else {
        out.back() += ch;
      }
    }
    return out;
  };
  const std::vector<std::string> names = split(head);
  std::vector<std::string> fields = split(row);
  const auto at = std::find(names.begin(), names.end(), column);
  if (at == names.end() || fields.size() != names.size()) throw std::invalid_argument("no column " + column);
  fields[static_cast<std::size_t>(at - names.begin())] = value;
  std::string out;
  for (const auto& f : fields) out += (out.empty() ? "" : ",") + f;
  return out + "\n";
}

/// A valid row with one field made bad: the reader must name that column on line 2.
struct BadField {
  std::string name;
  std::string column;
  std::string value;
};

void expect_bad_fields(const Reader& read, const std::string& head, const std::string& row,
                       const std::vector<BadField>& fields) {
  for (const auto& f : fields) expect_error(read, {f.name, head + with_field(head, row, f.column, f.value), 2, f.column});
}

const Reader kBelt = [](const std::filesystem::path& p, const ReadOptions& o) { (void)read_belt_csv(p, o); };
const Reader kCapsule = [](const std::filesystem::path& p, const ReadOptions& o) { (void)read_capsule_csv(p, o); };
const Reader kTruth = [](const std::filesystem::path& p, const ReadOptions& o) { (void)read_truth_csv(p, o); };
const Reader kTrack = [](const std::filesystem::path& p, const ReadOptions& o) { (void)read_track_csv(p, o); };

TEST(Malformed, BeltCases) {
  const std::vector<Case> cases = {
      {"empty file", "", 0, ""},
      {"header only is fine but wrong name", "mag_0_x,mag_0_y,mag_0_q,optic_0_dx,optic_0_dy\n", 1, "mag_0_z"},
      {"odd optic columns", "mag_0_x,mag_0_y,mag_0_z,optic_0_dx\n", 1, ""},
      {"truncated last line", kBeltHead + kBeltRow + "1.5,-2,3", 3, ""},
      {"missing field", kBeltHead + kBeltRow + "1.5,-2,3,4\n", 3, "optic_0_dy"},
      {"extra field", kBeltHead + "1.5,-2,3,4,5,6\n", 2, ""},
      {"empty line", kBeltHead + kBeltRow + "\n" + kBeltRow, 3, ""},
      {"semicolons", "mag_0_x;mag_0_y;mag_0_z;optic_0_dx;optic_0_dy\n", 1, "mag_0_x"},
  };
  for (const auto& c : cases) expect_error(kBelt, c);
  expect_bad_fields(kBelt, kBeltHead, kBeltRow,
                    {{"non-numeric", "mag_0_y", "abc"},
                     {"trailing garbage", "mag_0_y", "2x"},
                     {"NaN", "mag_0_x", "nan"},
                     {"inf", "mag_0_y", "-inf"},
                     {"huge exponent", "mag_0_z", "1e999"},
                     {"empty field", "mag_0_y", ""},
                     {"int8 overflow", "optic_0_dx", "128"},
                     {"int8 underflow", "optic_0_dy", "-129"},
                     {"fractional count", "optic_0_dx", "4.5"},
                     {"binary garbage", "mag_0_z", std::string("\x00\xff\x01", 3)},
                     {"plus sign", "mag_0_x", "+1"},
                     {"space", "mag_0_y", " 2"}});
}

TEST(Malformed, CapsuleCases) {
  const std::vector<Case> cases = {
      {"too few columns", "timer_hi,timer_lo\n", 0, ""},
      {"wrong header", "timer_lo,timer_hi,optic_0_dy,optic_0_dx,accel_x,accel_y,accel_z,gyro_x,gyro_y,gyro_z,mag_x,"
                       "mag_y,mag_z\n", 1, "timer_hi"},
      {"NaN", kCapsuleHead + kCapsuleRow + "1,22,0,7,0.1,-9.8,0.2,0.01,0,-0.01,NaN,0,-40\n", 3, "mag_x"},
      {"timer stands still", kCapsuleHead + kCapsuleRow + kCapsuleRow, 3, "timer_lo"},
      {"truncated", kCapsuleHead + kCapsuleRow.substr(0, 20), 2, ""},
  };
  for (const auto& c : cases) expect_error(kCapsule, c);
  expect_bad_fields(kCapsule, kCapsuleHead, kCapsuleRow,
                    {{"timer byte > 255", "timer_hi", "256"},
                     {"negative timer byte", "timer_lo", "-2"},
                     {"camera > int8", "optic_0_dx", "200"},
                     {"accel beyond int16", "accel_x", "20"},
                     {"gyro beyond int16", "gyro_y", "-4.5"},
                     {"mag beyond int16", "mag_z", "-4916"}});
}

TEST(Malformed, TruthAndTrackCases) {
  expect_error(kTruth, {"wrong header", "t_s,x\n", 1, "arc_length_mm"});
  expect_error(kTrack, {"wrong header", "t_s,x_mm,y_mm,z_mm,hx,hy\n", 1, "hz"});
  expect_error(kTrack, {"NaN", "t_s,x_mm,y_mm,z_mm,hx,hy,hz\n0,1,2,nan,1,0,0\n", 2, "z_mm"});
  expect_error(kTrack, {"bad alpha", "t_s,x_mm,y_mm,z_mm,hx,hy,hz,alpha\n0,1,2,3,1,0,0,x\n", 2, "alpha"});
  std::string truth = "t_s,arc_length_mm,path_length_mm,lumen_x_mm,lumen_y_mm,lumen_z_mm,body_x_mm,body_y_mm,"
                      "body_z_mm,belt_x_mm,belt_y_mm,belt_z_mm,qw,qx,qy,qz,hx,hy,hz,mx_Am2,my_Am2,mz_Am2,"
                      "gut_moving,belt_moving\n";
  expect_error(kTruth, {"flag 2", truth + "0,0,0,0,0,0,0,0,0,0,0,0,1,0,0,0,1,0,0,1,0,0,2,0\n", 2, "gut_moving"});
}

TEST(Malformed, OversizedLinesAndFiles) {
  ReadOptions opt;
  opt.max_line_bytes = 100;
  expect_error(kBelt, {"long line", kBeltHead + kBeltRow + std::string(5000, '1') + "\n", 3, ""}, opt);
  expect_error(kBelt, {"long line without newline", kBeltHead + std::string(3'000'000, '1'), 2, ""}, opt);
  expect_error(kBelt, {"long header", std::string(200, 'm') + "\n", 1, ""}, opt);
  ReadOptions small;
  small.max_file_bytes = 1000;
  std::string big = kBeltHead;
  while (big.size() < 2000) big += kBeltRow;
  expect_error(kBelt, {"big file", big, 0, ""}, small);
}

TEST(Malformed, MissingFileIsAnIoError) {
  EXPECT_THROW(read_belt_csv("/nonexistent/belt.csv"), IoError);
  EXPECT_THROW(read_capsule_csv("/"), IoError);
}

// Random byte mutations of valid files: every outcome is either a parse or a FormatError.
TEST(Malformed, RandomMutationsNeverCrash) {
  wf::test::TempDir dir;
  std::mt19937 rng(20221213);
  const std::vector<std::pair<std::string, Reader>> seeds = {
      {kBeltHead + kBeltRow + kBeltRow, kBelt},
      {kCapsuleHead + kCapsuleRow + kCapsuleRow2, kCapsule},
      {"t_s,x_mm,y_mm,z_mm,hx,hy,hz,alpha\n0,1,2,3,1,0,0,0.5\n0.02,1,2,3,1,0,0,\n", kTrack},
  };
  const std::string alphabet = "0123456789.,-+eE\n\r naif\x00\xff";
  int accepted = 0;
  int rejected = 0;
  for (int iter = 0; iter < 400; ++iter) {
    const auto& [seed, read] = seeds[static_cast<std::size_t>(iter) % seeds.size()];
    std::string text = seed;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const std::size_t at = rng() % text.size();
      const char ch = alphabet[rng() % alphabet.size()];
      switch (rng() % 3) {
        case 0: text[at] = ch; break;
        case 1: text.insert(text.begin() + static_cast<long>(at), ch); break;
        default: text.erase(at, 1 + rng() % 8); break;
      }
    }
    wf::test::spit(dir / "m.csv", text);
    try {
      read(dir / "m.csv", ReadOptions{});
      ++accepted;
    } catch (const FormatError&) {
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 0);
  EXPECT_GT(accepted, 0);
}

}  // namespace
}  // namespace wf::golden::io

namespace wf::golden::io {
namespace {

// The reader's fast decimal path gives exactly std::from_chars's double, and declines what it cannot do.
TEST(FastDecimal, SameDoubleAsFromChars) {
  std::mt19937_64 rng(7);
  for (int iter = 0; iter < 50000; ++iter) {
    const int ip_digits = static_cast<int>(rng() % 8);
    const int fp_digits = static_cast<int>(rng() % 9);
    std::string s = (rng() % 2 != 0) ? "-" : "";
    for (int d = 0; d < ip_digits; ++d) s += static_cast<char>('0' + rng() % 10);
    if (ip_digits == 0) s += '0';
    if (fp_digits > 0) {
      s += '.';
      for (int d = 0; d < fp_digits; ++d) s += static_cast<char>('0' + rng() % 10);
    }
    double fast = 0.0;
    double ref = 0.0;
    ASSERT_TRUE(detail::parse_plain_decimal(s, fast)) << s;
    std::from_chars(s.data(), s.data() + s.size(), ref);
    ASSERT_EQ(std::memcmp(&fast, &ref, sizeof fast), 0) << s;
  }
  double v = 0.0;
  EXPECT_FALSE(detail::parse_plain_decimal("1e5", v));
  EXPECT_FALSE(detail::parse_plain_decimal("1.", v));
  EXPECT_FALSE(detail::parse_plain_decimal("", v));
  EXPECT_FALSE(detail::parse_plain_decimal("-", v));
  EXPECT_FALSE(detail::parse_plain_decimal("1234567890123456", v));
  ASSERT_TRUE(detail::parse_plain_decimal("0.000000000000001", v));
  EXPECT_EQ(v, 1e-15);
  ASSERT_TRUE(detail::parse_plain_decimal("-0", v));
  EXPECT_TRUE(std::signbit(v));
}

}  // namespace
}  // namespace wf::golden::io
