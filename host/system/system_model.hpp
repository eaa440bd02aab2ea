#pragma once
// The timed system model around the chip (docs/system.md): the capsule samples its sensors every
// sample period and sends a frame over the RF link; the belt samples its magnetometers and merges the
// camera counts of the frame that arrived; the host runs the magnetic solver on the belt stream (a fix
// every [optimizer] update_loc_interval_ms) and the fix reaches the chip a configurable latency later;
// the host's chip driver feeds the chip every belt sample with golden's aged fix. The modules run in
// the SystemC kernel (system_model.cpp); this header does not include SystemC, so its users need not
// compile against it.
#include "golden/common/config/config.hpp"
#include "golden/common/records/samples.hpp"
#include "host/chip_driver/chip.hpp"
#include "host/chip_driver/chip_driver.hpp"

#include <cstddef>
#include <functional>
#include <vector>

namespace wf::host {

/// Settings of one system run.
struct SystemSettings {
  double fix_latency_s = 0.0;  ///< from the belt sample that completes a fix's window to the fix's arrival at the chip, s
  ChipMethod method = ChipMethod::kMagnetOFuse;  ///< odometry-mag or magnetofuse (the methods with host fixes)
};

/// What one system run did.
struct SystemResult {
  std::vector<golden::TrackSample> track;  ///< one row per belt sample from the first fix on (belt frame)
  std::size_t frames_sent = 0;             ///< capsule frames sent over the RF link
  std::size_t frames_lost = 0;             ///< frames the link lost (the belt merged zero counts)
  std::size_t fixes = 0;                   ///< fixes the host solver produced
  std::size_t fixes_delivered = 0;         ///< fixes that reached the chip before the run ended
  double mean_fix_delay_s = 0.0;           ///< mean time from a fix's window end to its first use by the chip, s
  double solver_wall_s = 0.0;              ///< wall-clock time the host solver took in total on this machine, s
  double sim_end_s = 0.0;                  ///< simulated time at the end of the run, s
};

/// Runs the system over a run's recorded world (truth, capsule frames with the RF link's outcome, belt
/// fields), with `chip` as the chip (empty: the fixed-point model). Starts the SystemC kernel; SystemC
/// elaborates once per process, so call this at most once per process. Throws std::invalid_argument
/// for a run without belt or capsule samples, or a method without host fixes. `progress` (may be
/// empty) is told the fraction of samples done now and then.
SystemResult run_system(const golden::RunData& run, const golden::Config& config, const SystemSettings& settings,
                        const ChipMaker& chip = {}, const std::function<void(double)>& progress = {});

}  // namespace wf::host
