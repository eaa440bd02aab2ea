// The system model's SystemC modules (docs/system.md). Every step is golden's or the chip driver's own
// function; what this file adds is *when* each thing happens and who hears of it:
//   Capsule --frames--> RfLink --frames or losses--> Belt --belt samples--> Host --samples--> ChipNode
//                                                                           Host --fixes--> FixLink --> ChipNode
// One frame per sample period. The chip is stepped once per belt sample as one transaction (its clock
// cycles run inside the chip object, e.g. tb::RtlChip), so the kernel sees samples, not cycles.
#include "host/system/system_model.hpp"

#include "golden/algorithms/method1/calibration.hpp"
#include "golden/algorithms/fusion/methods.hpp"
#include "golden/algorithms/fusion/register.hpp"
#include "golden/algorithms/magnetic/tracker.hpp"
#include "golden/testbed/rf_link.hpp"

#include <systemc>

#include <chrono>
#include <cmath>
#include <deque>
#include <exception>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>

namespace wf::host {
namespace {

namespace sc = sc_core;

constexpr std::size_t kProgressSteps = 200;  // progress callbacks per run

/// One frame slot on the RF link: the capsule sample it carries and whether the belt received it.
struct Frame {
  std::size_t k = 0;       ///< capsule sample index
  bool delivered = false;  ///< false: the link lost it (the belt's receiver saw nothing in this slot)
};
// sc_fifo prints its contents on request, so its element types need operator<<.
std::ostream& operator<<(std::ostream& o, const Frame& f) { return o << "frame " << f.k << (f.delivered ? "" : " lost"); }

/// Everything the modules share: the recorded world, the host's history, the result.
struct Context {
  const golden::RunData& run;
  const golden::Config& config;
  SystemSettings settings;
  sc::sc_time period;
  std::vector<golden::BeltSample> belt;         ///< equalized belt samples the host has seen (the driver's view)
  std::vector<golden::fusion::MagFix> fixes;    ///< fixes the chip side has received, in arrival order
  std::vector<std::size_t> available_at;        ///< belt sample at which each of them was first used
  SystemResult result;
  double fix_delay_sum_s = 0.0;
  std::exception_ptr error;  ///< the first exception a process threw (SystemC would swallow it)
};

/// Runs `body` in a SystemC process; an exception ends the process and is kept for run_system. The
/// run ends when no process can go on (every FIFO starved), so neither the normal end nor an error
/// needs sc_stop (which would print an info line).
template <typename F>
void guarded(Context& ctx, F&& body) {
  try {
    body();
  } catch (...) {
    if (!ctx.error) ctx.error = std::current_exception();
  }
}

/// One module of the chain: a single SystemC thread that runs body() under guarded().
class Stage : public sc::sc_module {
 public:
  Stage(const sc::sc_module_name& name, Context& ctx) : sc::sc_module(name), ctx_(ctx) {
    SC_HAS_PROCESS(Stage);
    SC_THREAD(run);
  }

 protected:
  /// What the thread does; returns when the module's input is done (or never, blocked on a FIFO).
  virtual void body() = 0;
  Context& ctx_;

 private:
  void run() {
    guarded(ctx_, [this] { body(); });
  }
};

/// The capsule: at every sample period it reads its IMU and cameras and sends frame k.
class Capsule : public Stage {
 public:
  sc::sc_fifo_out<Frame> out;  ///< to the RF link
  Capsule(const sc::sc_module_name& name, Context& ctx) : Stage(name, ctx) {}

 private:
  void body() override {
    for (std::size_t k = 0; k < ctx_.run.capsule.size(); ++k) {
      const sc::sc_time t_k = ctx_.period * static_cast<double>(k);
      if (t_k > sc::sc_time_stamp()) sc::wait(t_k - sc::sc_time_stamp());
      out.write(Frame{k, true});
    }
  }
};

/// The 433 MHz link: frame k arrives or is lost as golden's Gilbert-Elliott channel decided when the
/// world was simulated (CapsuleSample::delivered; golden/testbed/rf_link.hpp). Air time is far below
/// the sample period and is not modelled.
class RfLink : public Stage {
 public:
  sc::sc_fifo_in<Frame> in;    ///< from the capsule
  sc::sc_fifo_out<Frame> out;  ///< to the belt's receiver
  RfLink(const sc::sc_module_name& name, Context& ctx) : Stage(name, ctx) {}

 private:
  void body() override {
    for (;;) {
      Frame f = in.read();
      f.delivered = ctx_.run.capsule[f.k].delivered;
      ++ctx_.result.frames_sent;
      if (!f.delivered) ++ctx_.result.frames_lost;
      out.write(f);
    }
  }
};

/// The belt: in each frame slot it samples its magnetometers and merges the slot's camera counts
/// (golden::belt_cameras: zero counts for a lost frame), then sends the belt sample to the host.
class Belt : public Stage {
 public:
  sc::sc_fifo_in<Frame> in;               ///< from the RF link
  sc::sc_fifo_out<std::size_t> out;       ///< belt sample index, to the host (the sample is in `samples`)
  std::vector<golden::BeltSample> samples;  ///< what the belt sent, in order
  Belt(const sc::sc_module_name& name, Context& ctx) : Stage(name, ctx) {}

 private:
  void body() override {
    for (;;) {
      const Frame f = in.read();
      if (f.k >= ctx_.run.belt.size()) throw std::invalid_argument("the run has fewer belt than capsule samples");
      golden::BeltSample s = ctx_.run.belt[f.k];  // the recorded magnetometer fields of this slot
      golden::CapsuleSample frame = ctx_.run.capsule[f.k];
      frame.delivered = f.delivered;
      s.cameras = golden::belt_cameras(frame);
      samples.push_back(std::move(s));
      out.write(f.k);
    }
  }
};

/// A fix on its way from the host to the chip.
struct PendingFix {
  golden::fusion::MagFix fix;
  sc::sc_time made;     ///< when the host's solver had the window complete
  sc::sc_time arrival;  ///< made + the configured latency
};

/// The host -> chip link of the fixes: each fix arrives `latency` after the host made it. A timed
/// channel read by timestamp: a fix counts as arrived at every chip sample at or after its arrival
/// time, whatever the order of the processes within one simulated instant.
class FixLink {
 public:
  /// Sends `fix`, made now, arriving after `latency`.
  void send(const golden::fusion::MagFix& fix, const sc::sc_time& latency) {
    const sc::sc_time now = sc::sc_time_stamp();
    queue_.push_back({fix, now, now + latency});
  }
  /// Takes the fixes that have arrived by now, oldest first.
  std::vector<PendingFix> take_arrived() {
    std::vector<PendingFix> out;
    while (!queue_.empty() && queue_.front().arrival <= sc::sc_time_stamp()) {
      out.push_back(queue_.front());
      queue_.pop_front();
    }
    return out;
  }

 private:
  std::deque<PendingFix> queue_;
};

/// The host: the belt offset equalizer and the magnetic solver (golden::magnetic::MagneticTracker, a
/// fix every update_loc_interval_ms), one belt sample at a time; each fix leaves on the FixLink.
class Host : public Stage {
 public:
  sc::sc_fifo_in<std::size_t> in;    ///< belt samples
  sc::sc_fifo_out<std::size_t> out;  ///< the same samples, to the chip driver
  Host(const sc::sc_module_name& name, Context& ctx, const Belt& belt, FixLink& fixes)
      : Stage(name, ctx),
        belt_(belt),
        fixes_(fixes),
        tracker_(golden::method2_settings_from(ctx.config).magnetic),
        latency_(ctx.settings.fix_latency_s, sc::SC_SEC) {
  }

 private:
  void body() override {
    for (;;) {
      const std::size_t k = in.read();
      ctx_.belt.push_back(golden::method1::calibrated_belt({belt_.samples[k]}, ctx_.config.calibration).front());
      const auto t0 = std::chrono::steady_clock::now();
      const std::optional<golden::magnetic::MagneticFix> fix = tracker_.push(ctx_.belt.back(), k);
      ctx_.result.solver_wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      tracker_.take_warnings();  // localize prints them; the system run counts fixes only
      if (fix) {
        ++ctx_.result.fixes;
        fixes_.send(golden::fusion::mag_fix(*fix), latency_);
      }
      out.write(k);
    }
  }
  const Belt& belt_;
  FixLink& fixes_;
  golden::magnetic::MagneticTracker tracker_;
  sc::sc_time latency_;
};

/// The chip and the host's chip driver that feeds it (host::Method2Stream): every belt sample, the
/// fixes that have arrived join the driver's list, and the sample's cameras and the aged fix go
/// through the chip.
class ChipNode : public Stage {
 public:
  sc::sc_fifo_in<std::size_t> in;  ///< belt samples from the host
  ChipNode(const sc::sc_module_name& name, Context& ctx, FixLink& fixes, const ChipMaker& chip,
           const std::function<void(double)>& progress)
      : Stage(name, ctx),
        fixes_(fixes),
        progress_(progress),
        stream_(ctx.belt, ctx.fixes, ctx.available_at, ctx.config, ctx.run.imu_scale, ctx.settings.method, chip) {
  }
  /// The driver's run (track, trace).
  const FixedRun& result() const { return stream_.result(); }

 private:
  void body() override {
    for (;;) {
      const std::size_t k = in.read();
      for (const PendingFix& p : fixes_.take_arrived()) {
        ctx_.fixes.push_back(p.fix);
        ctx_.available_at.push_back(k);
        ctx_.fix_delay_sum_s += (sc::sc_time_stamp() - p.made).to_seconds();
        ++ctx_.result.fixes_delivered;
      }
      stream_.step(k);
      const std::size_t n = ctx_.run.capsule.size();
      if (progress_ && (k % (n / kProgressSteps + 1) == 0 || k + 1 == n))
        progress_(static_cast<double>(k + 1) / static_cast<double>(n));
    }
  }
  FixLink& fixes_;
  std::function<void(double)> progress_;
  Method2Stream stream_;
};

}  // namespace

SystemResult run_system(const golden::RunData& run, const golden::Config& config, const SystemSettings& settings,
                        const ChipMaker& chip, const std::function<void(double)>& progress) {
  if (run.capsule.empty() || run.belt.empty())
    throw std::invalid_argument("the system model needs a run with capsule and belt samples");
  if (settings.method == ChipMethod::kOdometryImu)
    throw std::invalid_argument("the system model runs the methods with host fixes: odometry-mag or magnetofuse");
  if (!(settings.fix_latency_s >= 0.0) || !std::isfinite(settings.fix_latency_s))
    throw std::invalid_argument("the fix latency must be a finite time >= 0");
  Context ctx{run, config, settings, sc::sc_time(run.sample_period_s, sc::SC_SEC), {}, {}, {}, {}, 0.0, {}};
  ctx.belt.reserve(run.belt.size());

  FixLink fix_link;
  Capsule capsule("capsule", ctx);
  RfLink rf("rf_link", ctx);
  Belt belt("belt", ctx);
  Host host("host", ctx, belt, fix_link);
  ChipNode chip_node("chip", ctx, fix_link, chip, progress);
  // One-deep FIFOs: each stage hands on a sample before the next one is made.
  sc::sc_fifo<Frame> capsule_to_rf("capsule_to_rf", 1);
  sc::sc_fifo<Frame> rf_to_belt("rf_to_belt", 1);
  sc::sc_fifo<std::size_t> belt_to_host("belt_to_host", 1);
  sc::sc_fifo<std::size_t> host_to_chip("host_to_chip", 1);
  capsule.out(capsule_to_rf);
  rf.in(capsule_to_rf);
  rf.out(rf_to_belt);
  belt.in(rf_to_belt);
  belt.out(belt_to_host);
  host.in(belt_to_host);
  host.out(host_to_chip);
  chip_node.in(host_to_chip);

  sc::sc_start();
  if (ctx.error) std::rethrow_exception(ctx.error);
  ctx.result.track = chip_node.result().track;
  ctx.result.sim_end_s = sc::sc_time_stamp().to_seconds();
  if (ctx.result.fixes_delivered > 0)
    ctx.result.mean_fix_delay_s = ctx.fix_delay_sum_s / static_cast<double>(ctx.result.fixes_delivered);
  return ctx.result;
}

}  // namespace wf::host
