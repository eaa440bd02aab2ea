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
#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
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

const Reader kBelt = [](const std::filesystem::path& p, const ReadOptions& o) { (void)read_belt_csv(p, o); };
const Reader kCapsule = [](const std::filesystem::path& p, const ReadOptions& o) { (void)read_capsule_csv(p, o); };
const Reader kTruth = [](const std::filesystem::path& p, const ReadOptions& o) { (void)read_truth_csv(p, o); };
const Reader kTrack = [](const std::filesystem::path& p, const ReadOptions& o) { (void)read_track_csv(p, o); };

/// A CSV file kind: its reader, header line and one valid data line.
struct CsvKind {
  const Reader& read;
  const std::string& head;
  const std::string& row;
};
const CsvKind kBeltCsv{kBelt, kBeltHead, kBeltRow};
const CsvKind kCapsuleCsv{kCapsule, kCapsuleHead, kCapsuleRow};

/// The bytes written as hex digit pairs in `hex`.
std::string from_hex(const std::string& hex) {
  std::string out;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) out += static_cast<char>(std::stoi(hex.substr(i, 2), nullptr, 16));
  return out;
}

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
}

TEST(Malformed, BadFieldValues) {
  // The cases are data (tests/io/data/bad_fields.json): a field's text is "value", or "value_hex" for bytes
  // that are not UTF-8.
  const std::map<std::string, const CsvKind*> kinds = {{"belt", &kBeltCsv}, {"capsule", &kCapsuleCsv}};
  std::ifstream in("tests/io/data/bad_fields.json");
  ASSERT_TRUE(in) << "run from the repository root";
  const nlohmann::json cases = nlohmann::json::parse(in);
  ASSERT_FALSE(cases.empty());
  for (const auto& c : cases) {
    const CsvKind& kind = *kinds.at(c.at("file").get<std::string>());
    const std::string column = c.at("column").get<std::string>();
    const std::string value = c.contains("value_hex") ? from_hex(c.at("value_hex").get<std::string>())
                                                      : c.at("value").get<std::string>();
    const std::string text = kind.head + with_field(kind.head, kind.row, column, value);
    expect_error(kind.read, {c.at("case").get<std::string>(), text, 2, column});
  }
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
