// Placeholder bodies so the public headers link while the implementation is written.
#include "golden/io/belt_csv.hpp"
#include "golden/io/capsule_csv.hpp"
#include "golden/io/format_error.hpp"
#include "golden/io/run_dir.hpp"
#include "golden/io/sha256.hpp"
#include "golden/io/track_csv.hpp"
#include "golden/io/truth_csv.hpp"

namespace wf::golden::io {
namespace {
[[noreturn]] void todo() { throw std::logic_error("wf::golden::io: not implemented yet"); }
}  // namespace

FormatError::FormatError(const std::filesystem::path& file, std::size_t line, const std::string& column,
                         const std::string& reason)
    : std::runtime_error(file.string() + ":" + std::to_string(line) + ": " + column + ": " + reason),
      file_(file), line_(line), column_(column), reason_(reason) {}

std::string write_belt_csv(const std::filesystem::path&, const std::vector<BeltSample>&) { todo(); }
std::vector<BeltSample> read_belt_csv(const std::filesystem::path&, const ReadOptions&) { todo(); }
std::string write_belt_ext_csv(const std::filesystem::path&, const std::vector<BeltSample>&) { todo(); }
void read_belt_ext_csv(const std::filesystem::path&, std::vector<BeltSample>&, const ReadOptions&) { todo(); }
int capsule_decimals(double) { todo(); }
std::string write_capsule_csv(const std::filesystem::path&, const std::vector<CapsuleSample>&,
                              const ImuScale&) { todo(); }
std::vector<CapsuleSample> read_capsule_csv(const std::filesystem::path&, const ReadOptions&) { todo(); }
std::string write_capsule_ext_csv(const std::filesystem::path&, const std::vector<CapsuleSample>&) { todo(); }
void read_capsule_ext_csv(const std::filesystem::path&, std::vector<CapsuleSample>&, const ReadOptions&) {
  todo();
}
std::string write_truth_csv(const std::filesystem::path&, const std::vector<TruthSample>&) { todo(); }
std::vector<TruthSample> read_truth_csv(const std::filesystem::path&, const ReadOptions&) { todo(); }
std::string track_file_name(std::string_view, std::string_view) { todo(); }
std::optional<TrackName> parse_track_file_name(std::string_view) { todo(); }
std::string write_track_csv(const std::filesystem::path&, const std::vector<TrackSample>&) { todo(); }
std::vector<TrackSample> read_track_csv(const std::filesystem::path&, const ReadOptions&) { todo(); }
void write_run_directory(const std::filesystem::path&, const RunData&) { todo(); }
RunData read_run_directory(const std::filesystem::path&, const ReadOptions&) { todo(); }
std::vector<std::string> verify_run_directory(const std::filesystem::path&) { todo(); }
std::string io_version() { return WF_IO_VERSION; }
Sha256::Sha256() : h_{} { todo(); }
void Sha256::update(const void*, std::size_t) { todo(); }
std::array<std::uint8_t, 32> Sha256::digest() { todo(); }
std::string Sha256::hex() { todo(); }
void Sha256::block(const std::uint8_t*) { todo(); }
std::string sha256_hex(std::string_view) { todo(); }
std::string sha256_file(const std::filesystem::path&) { todo(); }

}  // namespace wf::golden::io
