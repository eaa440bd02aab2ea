// Chip I/O record: flatten/unflatten, CSV and hex round trips, rejection of bad input.
#include "model/record/trace_io.hpp"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

namespace wf::model {
namespace {

ChipRecord random_record(std::mt19937_64& rng) {
  std::array<std::int64_t, kFieldCount> v{};
  for (int k = 0; k < kFieldCount; ++k) {
    const FormatInfo& f = *kFields[k].format;
    std::uniform_int_distribution<std::int64_t> d(f.min_raw(), f.max_raw());
    v[k] = d(rng);
  }
  return unflatten(v);
}

Trace random_trace() {
  std::mt19937_64 rng(3);
  Trace t;
  t.meta = {{"scenario", "unit"}, {"model", "test"}};
  for (int k = 0; k < kRegCount; ++k) t.regs[k] = k * 1000 - 7;
  for (int k = 0; k < 200; ++k) t.records.push_back(random_record(rng));
  return t;
}

void expect_same(const Trace& a, const Trace& b) {
  EXPECT_EQ(a.meta, b.meta);
  EXPECT_EQ(a.regs, b.regs);
  ASSERT_EQ(a.records.size(), b.records.size());
  for (std::size_t k = 0; k < a.records.size(); ++k) ASSERT_EQ(flatten(a.records[k]), flatten(b.records[k])) << k;
}

TEST(ModelRecord, CsvRoundTrip) {
  const Trace t = random_trace();
  std::stringstream ss;
  write_trace_csv(ss, t);
  expect_same(t, read_trace_csv(ss));
}

TEST(ModelRecord, HexRoundTrip) {
  const Trace t = random_trace();
  std::stringstream ss;
  write_trace_hex(ss, t);
  expect_same(t, read_trace_hex(ss));
}

TEST(ModelRecord, OutOfFormatValuesRejected) {
  std::array<std::int64_t, kFieldCount> v{};
  v[0] = 40000;  // accel_x is int16
  EXPECT_THROW(unflatten(v), std::invalid_argument);
}

TEST(ModelRecord, BadCsvNamesTheLine) {
  std::stringstream ss("# a = b\nnot,the,columns\n");
  try {
    read_trace_csv(ss);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
}

TEST(ModelRecord, HexLineHasTheDocumentedWidth) {
  Trace t;
  t.records.resize(1);
  std::stringstream ss;
  write_trace_hex(ss, t);
  std::string line, last;
  while (std::getline(ss, line)) last = line;
  std::size_t digits = 0;
  for (const FieldInfo& f : kFields) digits += static_cast<std::size_t>((f.format->w + 3) / 4);
  EXPECT_EQ(last.size(), digits + kFieldCount - 1);
}

}  // namespace
}  // namespace wf::model
