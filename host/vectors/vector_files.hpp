#pragma once
// Writes a vector set as files a bench and a tester read (docs/chip-pins.md, "Vector files"):
// inputs.hex / expect.hex / mask.hex ($readmemh, one hex digit per clk cycle), vectors.stil
// (IEEE 1450 STIL 1.0) and manifest.json (versions, hashes, counts, period).
#include "host/vectors/coverage.hpp"
#include "host/vectors/pin_vectors.hpp"

#include <filesystem>
#include <string>

namespace wf::host {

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

/// Writes all vector files into dir (created if needed); returns the manifest path.
std::filesystem::path write_vector_files(const std::filesystem::path& dir, const VectorSet& v,
                                         const VectorSettings& s, const VectorProvenance& p);

}  // namespace wf::host
