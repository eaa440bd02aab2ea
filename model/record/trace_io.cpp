// CSV and hex serialization of traces.
#include "model/record/trace_io.hpp"

#include <charconv>
#include <istream>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace wf::model {

namespace {

[[noreturn]] void fail(int line, const std::string& what) { throw TraceError(line, what); }

/// Which registers the header has set so far (a missing one must not silently read as 0).
using RegsSeen = std::array<bool, kRegCount>;

/// Fails unless every register had its header line.
void check_all_regs(const RegsSeen& seen) {
  for (int r = 0; r < kRegCount; ++r) {
    if (!seen[static_cast<std::size_t>(r)]) fail(0, std::string("no header line for register ") + kRegs[r].name);
  }
}

void write_header(std::ostream& os, const Trace& t, const char* lead) {
  for (const auto& [k, v] : t.meta) os << lead << ' ' << k << " = " << v << '\n';
  for (int r = 0; r < kRegCount; ++r) os << lead << " reg " << kRegs[r].name << " = " << t.regs[r] << '\n';
}

/// Parses one header line body ("key = value" or "reg Name = raw") into the trace.
void read_header(const std::string& body, Trace& t, RegsSeen& seen, int line) {
  const auto eq = body.find(" = ");
  if (eq == std::string::npos) fail(line, "header line without ' = '");
  const std::string key = body.substr(0, eq);
  const std::string value = body.substr(eq + 3);
  if (key.rfind("reg ", 0) == 0) {
    const std::string name = key.substr(4);
    for (int r = 0; r < kRegCount; ++r) {
      if (name == kRegs[r].name) {
        std::int64_t v = 0;
        const auto res = std::from_chars(value.data(), value.data() + value.size(), v);
        if (res.ec != std::errc() || res.ptr != value.data() + value.size()) {
          fail(line, "register " + name + ": '" + value + "' is not an integer");
        }
        if (seen[static_cast<std::size_t>(r)]) fail(line, "register " + name + " given twice");
        seen[static_cast<std::size_t>(r)] = true;
        t.regs[r] = v;
        return;
      }
    }
    fail(line, "unknown register " + name);
  }
  t.meta.emplace_back(key, value);
}

std::string trim_lead(const std::string& s, std::size_t n) {
  std::size_t k = n;
  while (k < s.size() && s[k] == ' ') ++k;
  return s.substr(k);
}

int hex_digits(const FormatInfo& f) { return (f.w + 3) / 4; }

/// One record's field values, in fields.def order.
using FieldValues = std::array<std::int64_t, kFieldCount>;

/// Reads a trace text of either form: blank lines are skipped, lines starting with `lead` are header
/// lines, and every other line goes to `parse(text, line)`, which returns the record's field values or
/// nothing for a line that holds no record (the CSV column names).
template <class Parse>
Trace read_trace_lines(std::istream& is, const std::string& lead, Parse&& parse) {
  Trace t;
  RegsSeen seen{};
  std::string s;
  int line = 0;
  while (std::getline(is, s)) {
    ++line;
    if (s.empty()) continue;
    if (s.rfind(lead, 0) == 0) {
      read_header(trim_lead(s, lead.size()), t, seen, line);
      continue;
    }
    const std::optional<FieldValues> v = parse(s, line);
    if (!v) continue;
    try {
      t.records.push_back(unflatten(*v));
    } catch (const std::invalid_argument& e) {
      fail(line, e.what());
    }
  }
  check_all_regs(seen);
  return t;
}

}  // namespace

void write_trace_csv(std::ostream& os, const Trace& t) {
  write_header(os, t, "#");
  for (int k = 0; k < kFieldCount; ++k) os << (k ? "," : "") << kFields[k].name;
  os << '\n';
  for (const ChipRecord& r : t.records) {
    const auto v = flatten(r);
    for (int k = 0; k < kFieldCount; ++k) os << (k ? "," : "") << v[k];
    os << '\n';
  }
}

Trace read_trace_csv(std::istream& is) {
  bool have_columns = false;
  return read_trace_lines(is, "#", [&](const std::string& s, int line) -> std::optional<FieldValues> {
    if (!have_columns) {
      std::string expect;
      for (int k = 0; k < kFieldCount; ++k) expect += std::string(k ? "," : "") + kFields[k].name;
      if (s != expect) fail(line, "column names differ from the record's (fields.def)");
      have_columns = true;
      return std::nullopt;
    }
    FieldValues v{};
    std::size_t pos = 0;
    for (int k = 0; k < kFieldCount; ++k) {
      const std::size_t end = s.find(',', pos);
      const std::string cell = s.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
      const auto res = std::from_chars(cell.data(), cell.data() + cell.size(), v[k]);
      if (res.ec != std::errc() || res.ptr != cell.data() + cell.size()) {
        fail(line, std::string("bad value in column ") + kFields[k].name);
      }
      if ((end == std::string::npos) != (k == kFieldCount - 1)) fail(line, "wrong number of columns");
      pos = end + 1;
    }
    return v;
  });
}

void write_trace_hex(std::ostream& os, const Trace& t) {
  write_header(os, t, "//");
  static const char* kHex = "0123456789abcdef";
  for (const ChipRecord& r : t.records) {
    const auto v = flatten(r);
    for (int k = 0; k < kFieldCount; ++k) {
      const FormatInfo& f = *kFields[k].format;
      const auto u = static_cast<std::uint64_t>(v[k]) &
                     (f.w == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << f.w) - 1);
      if (k) os << '_';
      for (int d = hex_digits(f) - 1; d >= 0; --d) os << kHex[(u >> (4 * d)) & 15u];
    }
    os << '\n';
  }
}

Trace read_trace_hex(std::istream& is) {
  return read_trace_lines(is, "//", [](const std::string& s, int line) -> std::optional<FieldValues> {
    FieldValues v{};
    std::size_t pos = 0;
    for (int k = 0; k < kFieldCount; ++k) {
      const FormatInfo& f = *kFields[k].format;
      const int n = hex_digits(f);
      if (pos + static_cast<std::size_t>(n) > s.size()) fail(line, "record too short");
      std::uint64_t u = 0;
      const auto res = std::from_chars(s.data() + pos, s.data() + pos + n, u, 16);
      if (res.ec != std::errc() || res.ptr != s.data() + pos + n) {
        fail(line, std::string("bad hex in field ") + kFields[k].name);
      }
      if (f.w < 64 && (u >> f.w) != 0) fail(line, std::string("field ") + kFields[k].name + " wider than its format");
      std::int64_t x = static_cast<std::int64_t>(u);
      if (f.is_signed && f.w < 64 && ((u >> (f.w - 1)) & 1u)) x -= std::int64_t{1} << f.w;
      v[k] = x;
      pos += static_cast<std::size_t>(n);
      if (k < kFieldCount - 1) {
        if (pos >= s.size() || s[pos] != '_') fail(line, "missing '_' separator");
        ++pos;
      }
    }
    if (pos != s.size()) fail(line, "trailing characters");
    return v;
  });
}

}  // namespace wf::model
