// Lock-step co-simulation: RTL against a reference, stop at the first mismatch, FST around it.
#include "tb/cosim/lockstep.hpp"

#include "model/formats/cast.hpp"
#include "tb/cosim/rtl_chip.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>

namespace wf::tb {

namespace {

/// Runs the stimulus through `chip` up to and including sample `last`; `next(k)` gives sample k's input
/// (nullptr past the last one); applies the writes in order. Calls `on_sample(k, in, out)` after each
/// sample; stops early when it returns false.
template <class Next, class OnSample>
void drive(RtlChip& chip, Next&& next, const std::vector<RegWrite>& writes, std::size_t last,
           const std::function<void(std::size_t)>& before, OnSample on_sample) {
  std::size_t w = 0;
  for (std::size_t k = 0; k <= last; ++k) {
    const model::ChipInput* in = next(k);
    if (in == nullptr) return;
    while (w < writes.size() && writes[w].before_sample <= k) {
      chip.write_reg(writes[w].addr, writes[w].raw);
      ++w;
    }
    if (before) before(k);
    const model::ChipOutput out = chip.step(*in);
    if (!on_sample(k, *in, out)) return;
  }
}

/// Sample k's input of a stream held in memory.
auto from_vector(const std::vector<model::ChipInput>& inputs) {
  return [&inputs](std::size_t k) { return k < inputs.size() ? &inputs[k] : nullptr; };
}

/// Re-runs the stream with the trace on for samples [first, last]; returns the FST path.
std::string write_window(const std::vector<model::ChipInput>& inputs, const std::vector<RegWrite>& writes,
                         std::size_t mismatch, const LockstepOptions& options) {
  if (options.fst_path.empty()) return {};
  RtlChip chip(RtlChip::Build::kTraced);
  chip.trace_open(options.fst_path);
  const std::size_t first = mismatch > options.window_before ? mismatch - options.window_before : 0;
  drive(chip, from_vector(inputs), writes, mismatch + 1,
        [&](std::size_t k) { chip.set_trace_active(k >= first); },
        [](std::size_t, const model::ChipInput&, const model::ChipOutput&) { return true; });
  chip.trace_close();
  return options.fst_path;
}

}  // namespace

std::string Mismatch::describe() const {
  char line[512];
  std::snprintf(line, sizeof line,
                "sample %zu field %s: expected 0x%llx (%.12g) actual 0x%llx (%.12g)%s%s", sample,
                field.c_str(), static_cast<unsigned long long>(expected), expected_real,
                static_cast<unsigned long long>(actual), actual_real,
                fst_path.empty() ? "" : ", waveform ", fst_path.c_str());
  return line;
}

std::optional<Mismatch> compare_outputs(std::size_t sample, const model::ChipOutput& expected,
                                        const model::ChipOutput& actual) {
  model::ChipRecord e;
  model::ChipRecord a;
  e.out = expected;
  a.out = actual;
  const auto ev = model::flatten(e);
  const auto av = model::flatten(a);
  for (int f = 0; f < model::kFieldCount; ++f) {
    const model::FieldInfo& info = model::kFields[f];
    if (!info.output || ev[static_cast<std::size_t>(f)] == av[static_cast<std::size_t>(f)]) continue;
    Mismatch m;
    m.sample = sample;
    m.field = info.name;
    m.expected = ev[static_cast<std::size_t>(f)];
    m.actual = av[static_cast<std::size_t>(f)];
    m.expected_real = model::to_real(m.expected, *info.format);
    m.actual_real = model::to_real(m.actual, *info.format);
    return m;
  }
  return std::nullopt;
}

LockstepReport run_lockstep_from(const InputSource& next, const std::vector<model::ChipInput>& history,
                                 const std::vector<RegWrite>& writes, const Reference& reference,
                                 const LockstepOptions& options) {
  std::vector<RegWrite> sorted = writes;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const RegWrite& a, const RegWrite& b) { return a.before_sample < b.before_sample; });
  LockstepReport report;
  RtlChip chip;
  if (reference.reset) reference.reset();
  std::size_t w = 0;
  const auto t0 = std::chrono::steady_clock::now();
  drive(chip, next, sorted, std::numeric_limits<std::size_t>::max(),
        [&](std::size_t k) {
          while (w < sorted.size() && sorted[w].before_sample <= k) {
            reference.write(sorted[w].addr, sorted[w].raw);
            ++w;
          }
        },
        [&](std::size_t k, const model::ChipInput& in, const model::ChipOutput& out) {
          ++report.samples;
          report.cycles += chip.last_sample_cycles();
          report.max_sample_cycles = std::max(report.max_sample_cycles, chip.last_sample_cycles());
          const model::ChipOutput want = reference.step(in);
          report.first = compare_outputs(k, want, out);
          return !report.first.has_value();
        });
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (report.first) {
    report.mismatches = 1;
    next(report.first->sample + 1);  // the waveform runs one sample past the mismatch, when there is one
    report.first->fst_path = write_window(history, sorted, report.first->sample, options);
  }
  return report;
}

LockstepReport run_lockstep(const std::vector<model::ChipInput>& inputs, const std::vector<RegWrite>& writes,
                            const Reference& reference, const LockstepOptions& options) {
  return run_lockstep_from(from_vector(inputs), inputs, writes, reference, options);
}

}  // namespace wf::tb
