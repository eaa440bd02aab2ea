// Vector files of a vector set, streamed while the set is generated. Every file is written atomically
// (temporary, fsync, rename), so a reader never sees a half-written file; the manifest is written last and
// carries every file's hash.
#include "host/vectors/vector_files.hpp"

#include "golden/common/io/atomic_file.hpp"
#include "golden/common/io/sha256.hpp"
#include "model/formats/chip_pins.hpp"
#include "model/formats/sv_package.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <optional>
#include <utility>
#include <vector>

namespace wf::host {

namespace {

namespace fs = std::filesystem;

/// Bytes a stream buffers before it hashes and writes them.
constexpr std::size_t kFlushBytes = std::size_t{1} << 20;

/// One output file written in chunks: atomic (golden/common/io/atomic_file.hpp) and hashed on the way.
class HashedStream {
 public:
  explicit HashedStream(const fs::path& target) : file_(target) { buf_.reserve(2 * kFlushBytes); }
  std::string& buf() { return buf_; }
  /// Writes the buffer out once it is large.
  void maybe_flush() {
    if (buf_.size() >= kFlushBytes) flush();
  }
  /// Commits the file; returns its SHA-256.
  std::string commit() {
    flush();
    file_.commit();
    return sha_.hex();
  }

 private:
  void flush() {
    sha_.update(buf_);
    file_.write(buf_);
    buf_.clear();
  }
  golden::io::AtomicFile file_;
  golden::io::Sha256 sha_;
  std::string buf_;
};

/// Appends one vectors.hex line (layout in vector_files.hpp): n cycles (1 ... kHexRunMax) of c.in, c's
/// outputs compared after the last of them.
void put_hex_word(std::string& b, const PinCycle& c, std::size_t n) {
  static constexpr char kDigits[] = "0123456789abcdef";
  const auto word = static_cast<unsigned>(c.in) | (static_cast<unsigned>(c.expect) << kHexExpectShift) |
                    (static_cast<unsigned>(c.mask) << kHexMaskShift) | (static_cast<unsigned>(n - 1) << kHexRunShift);
  const char line[4] = {kDigits[(word >> 8) & 0xfu], kDigits[(word >> 4) & 0xfu], kDigits[word & 0xfu], '\n'};
  b.append(line, 4);
}

/// STIL characters of one cycle's inputs ("0"/"1", kInPinNames order) and outputs ("L"/"H"/"X").
std::string stil_in(const PinCycle& p) {
  std::string s;
  for (int k = 0; k < kInPins; ++k) s += ((p.in >> k) & 1u) ? '1' : '0';
  return s;
}
std::string stil_out(const PinCycle& p) {
  std::string s;
  for (int k = 0; k < kOutPins; ++k) s += !((p.mask >> k) & 1u) ? 'X' : ((p.expect >> k) & 1u) ? 'H' : 'L';
  return s;
}
/// "L"/"H"/"X" of an expected level.
char stil_expect(const std::optional<bool>& e) { return !e ? 'X' : *e ? 'H' : 'L'; }

std::string group(const char* const* names, int n) {
  std::string s;
  for (int k = 0; k < n; ++k) s += (k ? " + " : "") + std::string(names[k]);
  return s;
}

/// Macro name of an SPI bit: "b", the MOSI level, the MISO and irq expectations ("b1HX").
std::string macro_name(const SpiBit& b) {
  return std::string("b") + (b.mosi ? '1' : '0') + stil_expect(b.miso) + stil_expect(b.irq);
}

/// The bits of one SPI byte, MSB first.
constexpr std::size_t kBitsPerByte = model::kByteBits;
using SpiByte = std::array<SpiBit, kBitsPerByte>;

/// Bits of a byte macro: kWrite = MOSI `value`, MISO not compared, irq low (command and data bytes the
/// master writes); kRead / kReadIrq = MOSI 0, MISO expected `value`, irq low / high (read-backs, records).
enum class ByteKind { kWrite, kRead, kReadIrq };
SpiByte byte_bits(ByteKind k, unsigned value) {
  SpiByte bits{};
  for (int i = 0; i < model::kByteBits; ++i) {
    const bool v = ((value >> (model::kByteBits - 1 - i)) & 1u) != 0;
    SpiBit& b = bits[static_cast<std::size_t>(i)];
    b.mosi = k == ByteKind::kWrite && v;
    if (k != ByteKind::kWrite) b.miso = v;
    b.irq = k == ByteKind::kReadIrq;
  }
  return bits;
}
/// Byte macro name: "Bw" + two hex digits + "L" (kWrite), "Br..L" (kRead), "Br..H" (kReadIrq).
std::string byte_macro_name(ByteKind k, unsigned value) {
  return fmt::format("B{}{:02x}{}", k == ByteKind::kWrite ? 'w' : 'r', value, k == ByteKind::kReadIrq ? 'H' : 'L');
}
/// The byte macro a byte's bits are, if any.
std::optional<std::string> byte_macro(const SpiByte& bits) {
  unsigned mosi = 0;
  unsigned miso = 0;
  bool all_x = true;
  bool all_set = true;
  for (const SpiBit& b : bits) {
    mosi = (mosi << 1) | (b.mosi ? 1u : 0u);
    miso = (miso << 1) | (b.miso.value_or(false) ? 1u : 0u);
    all_x = all_x && !b.miso;
    all_set = all_set && b.miso.has_value();
  }
  const std::optional<bool> irq = bits[0].irq;
  for (const SpiBit& b : bits) {
    if (b.irq != irq) return std::nullopt;
  }
  if (all_x && irq == false) return byte_macro_name(ByteKind::kWrite, mosi);
  if (all_set && mosi == 0 && irq) return byte_macro_name(*irq ? ByteKind::kReadIrq : ByteKind::kRead, miso);
  return std::nullopt;
}

/// One V (with `first`: also starts clk_i's pulse waveform), as a Loop when n > 1.
void put_vector(std::string& os, const PinCycle& c, std::size_t n, bool first) {
  const std::string v = std::string("V { ") + (first ? "clk_i = P; " : "") + "pins_in = " + stil_in(c) +
                        "; pins_out = " + stil_out(c) + "; }";
  if (n > 1) {
    os += "  Loop " + std::to_string(n) + " { " + v + " }\n";
  } else {
    os += "  " + v + "\n";
  }
}

/// Everything of vectors.stil before the Pattern's statements: IEEE 1450-1999 (STIL 1.0) header,
/// signals, the waveform table, one macro per kind of SPI bit (MOSI 0/1 x MISO L/H/X x irq L/H/X) and
/// one per byte of each ByteKind (written out as V statements, not as calls of the bit macros), burst
/// and exec.
std::string stil_head(const VectorSettings& s, const VectorProvenance& p) {
  const double t = s.period_ns;
  std::ostringstream os;
  os << "STIL 1.0;\n\n"
     << "Header {\n  Title \"wf_chip vectors\";\n  Source \"" << p.trace_path << "\";\n"
     << "  Ann {* generated by wcefuse vectors " << p.tool_version << "; one vector per clk_i cycle *}\n}\n\n";
  os << "Signals {\n  clk_i In;\n";
  for (const char* n : kInPinNames) os << "  " << n << " In;\n";
  for (const char* n : kOutPinNames) os << "  " << n << " Out;\n";
  os << "}\n\nSignalGroups {\n  pins_in = '" << group(kInPinNames, kInPins) << "';\n  pins_out = '"
     << group(kOutPinNames, kOutPins) << "';\n}\n\n";
  // Inputs change at the start of the period, clk_i rises at half, outputs are strobed at 90 %.
  os << "Timing {\n  WaveformTable wft {\n    Period '" << fmt::format("{}ns", t) << "';\n    Waveforms {\n"
     << "      clk_i { P { '0ns' D; '" << fmt::format("{}ns", t / 2) << "' U; '" << fmt::format("{}ns", t * 3 / 4)
     << "' D; } }\n"
     << "      pins_in { 01 { '0ns' D/U; } }\n"
     << "      pins_out { LHX { '0ns' X; '" << fmt::format("{}ns", t * 9 / 10) << "' L/H/X; } }\n"
     << "    }\n  }\n}\n\n";
  os << "PatternBurst burst {\n  PatList { wf_chip_pattern; }\n}\n\n"
     << "PatternExec {\n  Timing;\n  PatternBurst burst;\n}\n\n";
  // One SPI bit (docs/chip-pins.md, "Timing"): SCK low with MOSI set, the strobe, SCK high.
  os << "MacroDefs {\n";
  for (const bool mosi : {false, true}) {
    for (const std::optional<bool> miso : {std::optional<bool>(false), std::optional<bool>(true), std::optional<bool>()}) {
      for (const std::optional<bool> irq : {std::optional<bool>(false), std::optional<bool>(true), std::optional<bool>()}) {
        const SpiBit b{mosi, miso, irq};
        std::string body;
        for (const PinRun& r : spi_bit_runs(b, s)) {
          if (r.n > 0) put_vector(body, r.cycle, r.n, false);
        }
        os << "  " << macro_name(b) << " {\n" << body << "  }\n";
      }
    }
  }
  // One SPI byte: 8 bits as above. Most of a set is record and register bytes, so a byte macro call
  // instead of 8 bit calls is what keeps vectors.stil small.
  for (const ByteKind k : {ByteKind::kWrite, ByteKind::kRead, ByteKind::kReadIrq}) {
    for (unsigned v = 0; v < (1u << model::kByteBits); ++v) {
      std::string body;
      for (const SpiBit& b : byte_bits(k, v)) {
        for (const PinRun& r : spi_bit_runs(b, s)) {
          if (r.n > 0) put_vector(body, r.cycle, r.n, false);
        }
      }
      os << "  " << byte_macro_name(k, v) << " {\n" << body << "  }\n";
    }
  }
  os << "}\n\n";
  os << "Pattern wf_chip_pattern {\n  W wft;\n";
  return os.str();
}

}  // namespace

std::string formats_hash() { return golden::io::sha256_hex(model::sv_package_text()); }

std::string rtl_hash(const fs::path& source_dir) {
  std::ifstream list(source_dir / "rtl" / "wf_rtl.f");
  if (!list) return "unknown";
  golden::io::Sha256 h;
  std::string line;
  while (std::getline(list, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::ifstream f(source_dir / line, std::ios::binary);
    if (!f) return "unknown";
    std::stringstream text;
    text << f.rdbuf();
    h.update(line);
    h.update(text.str());
  }
  return h.hex();
}

struct VectorFileWriter::Impl {
  Impl(const fs::path& d, const VectorSettings& st, VectorProvenance pr)
      : dir(d), s(st), p(std::move(pr)), vec(d / "vectors.hex"), stil(d / "vectors.stil") {
    stil.buf() += stil_head(s, p);
  }
  /// Adds n cycles of c to vectors.hex. Cycles compared nowhere wait as a run of equal inputs; a
  /// compared cycle with the same inputs ends that run in one word (an SPI bit's strobe closes its low
  /// phase), any other compared cycle is a word of its own.
  void hex(const PinCycle& c, std::size_t n) {
    if (c.mask == 0) {
      if (hex_n > 0 && hex_in != c.in) flush_hex();
      hex_in = c.in;
      hex_n += n;
      return;
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (hex_n > 0 && hex_in != c.in) flush_hex();
      // Whole words of the run first, its remainder goes into the compared word.
      const std::size_t rest = hex_n % kHexRunMax;
      hex_n -= rest;
      flush_hex();
      const std::size_t last = rest + 1;  // cycles of the compared word
      put_hex_word(vec.buf(), c, last);
      ++words;
    }
    vec.maybe_flush();
  }
  /// Writes the pending run (nothing compared) as words of at most kHexRunMax cycles.
  void flush_hex() {
    const PinCycle idle{hex_in, 0, 0};
    for (; hex_n > 0; ++words) {
      const std::size_t k = std::min(hex_n, kHexRunMax);
      put_hex_word(vec.buf(), idle, k);
      hex_n -= k;
    }
    vec.maybe_flush();
  }
  /// Writes the pending SPI bits: one byte macro call for a byte of a ByteKind, else one call per bit.
  void flush_bits() {
    if (bits_n == 0) return;
    std::optional<std::string> m;
    if (bits_n == kBitsPerByte) m = byte_macro(bits);
    if (m) {
      stil.buf() += "  M " + *m + ";\n";
    } else {
      for (std::size_t i = 0; i < bits_n; ++i) stil.buf() += "  M " + macro_name(bits[i]) + ";\n";
    }
    bits_n = 0;
    stil.maybe_flush();
  }
  /// Writes the pending run of equal cycles as one V or Loop.
  void flush_run() {
    if (run_n == 0) return;
    put_vector(stil.buf(), run, run_n, first);
    first = false;
    run_n = 0;
    stil.maybe_flush();
  }
  fs::path dir;
  VectorSettings s;
  VectorProvenance p;
  HashedStream vec, stil;
  std::uint8_t hex_in = 0;  // inputs of the pending vectors.hex run (nothing compared)
  std::size_t hex_n = 0;    // its length (any; written as words of at most kHexRunMax cycles)
  std::size_t words = 0;   // vectors.hex words written
  PinCycle run;            // pending STIL run
  std::size_t run_n = 0;   // its length
  bool first = true;       // no V written yet (the first starts clk_i)
  SpiByte bits{};          // pending SPI bits: the bits of a transaction arrive without cycles between
  std::size_t bits_n = 0;  // them and start at a byte boundary, so every 8 pending bits are one byte
};

VectorFileWriter::VectorFileWriter(const fs::path& dir, const VectorSettings& s, VectorProvenance p) {
  fs::create_directories(dir);
  impl_ = std::make_unique<Impl>(dir, s, std::move(p));
}

VectorFileWriter::~VectorFileWriter() = default;

void VectorFileWriter::cycles(const PinCycle& c, std::size_t n) {
  if (n == 0) return;
  impl_->flush_bits();
  impl_->hex(c, n);
  if (impl_->run_n > 0 && !(impl_->run == c)) impl_->flush_run();
  impl_->run = c;
  impl_->run_n += n;
}

void VectorFileWriter::spi_bit(const SpiBit& b, const VectorSettings& s) {
  Impl& w = *impl_;
  const auto runs = spi_bit_runs(b, s);
  for (const PinRun& r : runs) w.hex(r.cycle, r.n);
  w.flush_run();
  if (w.first) {
    // Only a V can start clk_i's waveform, so a set that began with a bit writes that bit's runs.
    for (const PinRun& r : runs) {
      w.run = r.cycle;
      w.run_n = r.n;
      w.flush_run();
    }
    return;
  }
  w.bits[w.bits_n++] = b;
  if (w.bits_n == kBitsPerByte) w.flush_bits();
}

fs::path VectorFileWriter::finish(const VectorCounts& c) {
  Impl& w = *impl_;
  w.flush_bits();
  w.flush_run();
  w.flush_hex();
  w.stil.buf() += "}\n";
  const VectorProvenance& p = w.p;
  const VectorSettings& s = w.s;
  nlohmann::json m;
  m["kind"] = "wf_chip pin vectors";
  m["tool_version"] = p.tool_version;
  m["model"] = p.model;
  m["formats_sha256"] = formats_hash();
  m["rtl_sha256"] = p.rtl_sha256;
  m["trace"] = p.trace_path;
  m["trace_sha256"] = p.trace_sha256;
  m["period_ns"] = s.period_ns;
  m["clk_per_sck_half"] = s.clk_per_sck_half;
  m["cycles"] = c.cycles;
  m["vectors"] = c.cycles;
  m["hex_words"] = w.words;
  m["hex_run_max"] = kHexRunMax;
  m["samples"] = c.samples;
  m["transactions"] = c.transactions;
  m["program_cycles"] = c.program_cycles;
  m["compare_cycles"] = c.compare_cycles;
  m["coverage"] = {{"line", coverage_line(p.coverage)},
                   {"sticky_seen", p.coverage.sticky_seen},
                   {"sticky_missed", p.coverage.sticky_missed},
                   {"live_seen", p.coverage.live_seen},
                   {"live_missed", p.coverage.live_missed}};
  m["input_pins"] = std::vector<std::string>(std::begin(kInPinNames), std::end(kInPinNames));
  m["output_pins"] = std::vector<std::string>(std::begin(kOutPinNames), std::end(kOutPinNames));
  m["files"]["vectors.hex"] = w.vec.commit();
  m["files"]["vectors.stil"] = w.stil.commit();
  golden::io::write_file_atomic(w.dir / "manifest.json", m.dump(2) + "\n");
  return w.dir / "manifest.json";
}

fs::path write_vector_files(const fs::path& dir, const VectorSet& v, const VectorSettings& s,
                            const VectorProvenance& p) {
  VectorFileWriter w(dir, s, p);
  std::size_t i = 0;
  while (i < v.cycles.size()) {
    std::size_t j = i + 1;
    while (j < v.cycles.size() && v.cycles[j] == v.cycles[i]) ++j;
    w.cycles(v.cycles[i], j - i);
    i = j;
  }
  return w.finish(v.counts);
}

}  // namespace wf::host
