// The fast build of wf_top (verilated without tracing): every co-simulation runs on it.
#include "Vwf_top.h"
#include "tb/cosim/rtl_backend_impl.hpp"

namespace wf::tb {

std::unique_ptr<RtlBackend> make_fast_backend() { return std::make_unique<VerilatedBackend<Vwf_top, NoTrace>>(); }

}  // namespace wf::tb
