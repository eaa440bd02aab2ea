// The fast build of wf_top (verilated without tracing): every co-simulation runs on it.
#include "Vwf_top.h"
#include "Vwf_top___024root.h"  // the scheduler's members, for the tick without a falling-edge evaluation
#include "tb/cosim/rtl_backend_impl.hpp"

namespace wf::tb {

// Verilator 5.006 (the version scripts/setup.sh installs) has the member tick() relies on: a change of
// its scheduler shows here rather than as a silently slower co-simulation.
#if VERILATOR_VERSION_INTEGER >= 5000000 && VERILATOR_VERSION_INTEGER < 5007000
static_assert(VerilatedBackend<Vwf_top, NoTrace>::kCanSkipFallingEval,
              "Verilator 5.006's Vwf_top___024root::__Vtrigrprev__TOP__clk_i is missing");
#endif

std::unique_ptr<RtlBackend> make_fast_backend() { return std::make_unique<VerilatedBackend<Vwf_top, NoTrace>>(); }

}  // namespace wf::tb
