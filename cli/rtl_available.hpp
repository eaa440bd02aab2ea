#pragma once
// Whether this wcefuse was built with the verilated RTL (WF_HAVE_RTL, set by cli/CMakeLists.txt when
// tb/cosim exists, i.e. Verilator was found and WF_WITH_VERILATOR is not OFF), and what the commands
// that need it say when it is not.
#ifndef WF_HAVE_RTL
#define WF_HAVE_RTL 0
#endif

namespace wf::cli {

/// Set when the verilated chip (tb/cosim) is linked in.
inline constexpr bool kHaveRtl = WF_HAVE_RTL != 0;

/// The reason given by every command that needs the verilated chip in a build without it.
inline constexpr const char* kNoRtlMessage =
    "this wcefuse was built without the verilated RTL (Verilator not found, or configured with "
    "-DWF_WITH_VERILATOR=OFF); install Verilator (scripts/setup.sh) and reconfigure with "
    "-DWF_WITH_VERILATOR=ON";

}  // namespace wf::cli
