// The traced build of wf_top (verilated with FST tracing): re-runs the samples around a mismatch.
#include "Vwf_top_traced.h"
#include "tb/cosim/rtl_backend_impl.hpp"
#include "verilated_fst_c.h"

namespace wf::tb {

std::unique_ptr<RtlBackend> make_traced_backend() {
  return std::make_unique<VerilatedBackend<Vwf_top_traced, VerilatedFstC>>();
}

}  // namespace wf::tb
