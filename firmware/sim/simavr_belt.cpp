// libsimavr harness for the belt image and the expectation from the replayed table.
#include "firmware/sim/simavr_belt.hpp"

#include "firmware/capsule/wf_capsule.h"
#include "firmware/sim/wf_sim_table.h"

extern "C" {
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_elf.h>
}

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace wf::fw::sim {

namespace {

/// Appends each byte the UART shifts out.
void on_uart_byte(avr_irq_t* /*irq*/, std::uint32_t value, void* param) {
  static_cast<std::vector<std::uint8_t>*>(param)->push_back(static_cast<std::uint8_t>(value));
}

/// simavr sleeps in real time while the core idles; simulated time needs no waiting.
void no_wall_clock_sleep(avr_t* /*avr*/, avr_cycle_count_t /*how_long*/) {}

/// The image's USART1 ('1' in simavr's naming).
constexpr char kUart = '1';

}  // namespace

SimavrResult run_belt_image(const SimavrRun& run) {
  elf_firmware_t fw{};
  std::string path = run.elf.string();
  if (elf_read_firmware(path.c_str(), &fw) != 0) throw std::runtime_error("cannot read ELF " + path);
  avr_t* avr = avr_make_mcu_by_name("atmega32u4");
  if (!avr) throw std::runtime_error("libsimavr has no atmega32u4 core");
  avr_init(avr);
  avr->frequency = run.cpu_hz;
  avr_load_firmware(avr, &fw);
  // avr_load_firmware copied the images; elf_read_firmware's buffers are ours to free.
  std::free(fw.flash);
  std::free(fw.eeprom);
  std::free(fw.fuse);
  std::free(fw.lockbits);
  fw.flash = fw.eeprom = fw.fuse = fw.lockbits = nullptr;
  avr->log = 0;
  avr->sleep = no_wall_clock_sleep;

  std::uint32_t flags = 0;
  avr_ioctl(avr, AVR_IOCTL_UART_GET_FLAGS(kUart), &flags);
  flags &= ~static_cast<std::uint32_t>(AVR_UART_FLAG_STDIO);
  avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS(kUart), &flags);
  SimavrResult result;
  avr_irq_t* out = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ(kUart), UART_IRQ_OUTPUT);
  avr_irq_register_notify(out, on_uart_byte, &result.uart);

  const auto limit = static_cast<avr_cycle_count_t>(run.max_seconds * run.cpu_hz);
  int state = cpu_Running;
  while (state != cpu_Done && state != cpu_Crashed && avr->cycle < limit) state = avr_run(avr);
  result.simulated_s = static_cast<double>(avr->cycle) / run.cpu_hz;
  result.finished = state == cpu_Done;
  avr_irq_unregister_notify(out, on_uart_byte, &result.uart);
  avr_terminate(avr);
  if (state == cpu_Crashed) throw std::runtime_error("the AVR core crashed running " + path);
  return result;
}

std::int64_t table_total_dx() {
  std::int64_t sum = 0;
  for (int r = 0; r < WF_SIM_ROWS; ++r) sum += wf_sim_cam_table[r][0];
  return sum;
}

std::vector<golden::BeltSample> expected_belt_samples(const CodecSettings& settings) {
  const wf_capsule_settings cs = wf_capsule_default_settings();
  // The image's capsule sends on any count; still runs in the table are shorter than the heartbeat,
  // so a frame goes out exactly in rows with a count (checked here so a table change cannot hide it).
  int still = 0;
  std::vector<golden::BeltSample> out;
  CounterTracker dx;
  CounterTracker dy;
  bool have = false;
  std::uint16_t cum_dx = 0;
  std::uint16_t cum_dy = 0;
  std::uint16_t vis_dx = 0;
  std::uint16_t vis_dy = 0;
  int sent = 0;
  for (int r = 0; r < WF_SIM_ROWS; ++r) {
    const std::int8_t cdx = wf_sim_cam_table[r][0];
    const std::int8_t cdy = wf_sim_cam_table[r][1];
    cum_dx = static_cast<std::uint16_t>(cum_dx + static_cast<std::uint16_t>(cdx));
    cum_dy = static_cast<std::uint16_t>(cum_dy + static_cast<std::uint16_t>(cdy));
    const bool moving = cdx != 0 || cdy != 0;
    still = moving ? 0 : still + 1;
    if (still >= cs.heartbeat_periods) throw std::logic_error("sim table has a still run >= heartbeat");
    if (moving && ++sent % WF_SIM_DROP_EVERY != 0) {
      have = true;
      vis_dx = cum_dx;
      vis_dy = cum_dy;
    }
    golden::BeltSample s;
    s.t_s = r * settings.sample_period_s;
    for (int m = 0; m < WF_SIM_MAGS; ++m) {
      s.b_T.emplace_back(golden::Vec3(wf_sim_mag_table[r][m][0], wf_sim_mag_table[r][m][1],
                                      wf_sim_mag_table[r][m][2]) * settings.mag_T_per_lsb);
    }
    if (have) {
      dx.observe(vis_dx, settings.counters_from_boot);
      dy.observe(vis_dy, settings.counters_from_boot);
    }
    golden::CameraReport cam;
    cam.dx = dx.take();
    cam.dy = dy.take();
    cam.squal = have ? 200 : 0;
    s.cameras.assign(settings.cameras, cam);
    out.push_back(s);
  }
  return out;
}

}  // namespace wf::fw::sim
