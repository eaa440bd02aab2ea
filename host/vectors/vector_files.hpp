#pragma once
// Writes a vector set as files a bench and a tester read (docs/chip-pins.md, "Vector files"):
// vectors.hex ($readmemh, one 12-bit word per run of up to 16 clk cycles of equal inputs), vectors.stil
// (IEEE 1450 STIL 1.0, one macro per kind of SPI bit) and manifest.json (versions, hashes, counts, period).
#include "host/vectors/coverage.hpp"
#include "host/vectors/pin_vectors.hpp"

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

namespace wf::host {

/// vectors.hex word layout (three hex digits per line): bits 3:0 the driven pins (InPin order) for a run
/// of 1 + bits 11:8 cycles; bits 5:4 the expected outputs and bits 7:6 their compare mask (OutPin order),
/// which apply after the run's last cycle only (earlier cycles are not compared). An SPI bit is two words
/// (SCK low ending with the strobe, SCK high), so the words, not the cycles, set the file's size.
inline constexpr int kHexExpectShift = 4;
/// Bit position of the mask in a vectors.hex word.
inline constexpr int kHexMaskShift = 6;
/// Bit position of the run length - 1 in a vectors.hex word.
inline constexpr int kHexRunShift = 8;
/// Longest run one vectors.hex word holds [clk cycles] (a 4-bit count field); longer runs take several words.
inline constexpr std::size_t kHexRunMax = 16;

/// Provenance written into the manifest.
struct VectorProvenance {
  std::string trace_path;    ///< the trace the vectors come from
  std::string trace_sha256;  ///< SHA-256 of that file
  std::string tool_version;  ///< wcefuse version
  std::string rtl_sha256;    ///< SHA-256 over the RTL files in rtl/wf_rtl.f order, or "unknown"
  std::string model;         ///< trace's "model" header line
  StatusCoverage coverage;   ///< status bits and live flags the compared records show
};

/// SHA-256 of the generated SV package text: changes whenever a format, register, field or command does.
std::string formats_hash();

/// SHA-256 over the files listed in rtl/wf_rtl.f (relative to source_dir), or "unknown" if missing.
std::string rtl_hash(const std::filesystem::path& source_dir);

/// Streams a vector set into the files of `dir` while it is generated (bounded memory, every file
/// written atomically): vectors.hex and vectors.stil, then finish() writes manifest.json.
class VectorFileWriter : public CycleSink {
 public:
  /// Creates `dir` if needed and opens the temporaries; throws golden::io::IoError.
  VectorFileWriter(const std::filesystem::path& dir, const VectorSettings& s, VectorProvenance p);
  ~VectorFileWriter() override;
  VectorFileWriter(const VectorFileWriter&) = delete;
  VectorFileWriter& operator=(const VectorFileWriter&) = delete;

  void cycles(const PinCycle& c, std::size_t n) override;
  void spi_bit(const SpiBit& b, const VectorSettings& s) override;
  /// Commits the files and writes the manifest with `c`; returns the manifest path.
  std::filesystem::path finish(const VectorCounts& c);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes an in-memory vector set (VectorFileWriter); returns the manifest path.
std::filesystem::path write_vector_files(const std::filesystem::path& dir, const VectorSet& v,
                                         const VectorSettings& s, const VectorProvenance& p);

}  // namespace wf::host
