// The one list of localization methods known to `wcefuse localize`. To add a method: give your library a
// function `void wf::golden::register_<name>_localizers()` that calls wf::golden::register_localizer(...)
// (golden/algorithms/localize/registry.hpp), link the library into the CLI (wf_cli_uses), and add one include and
// one call below. Explicit calls, not static initializers: the linker drops unreferenced objects of
// static libraries, and with them their initializers.
#include "cli/localizers.hpp"

#include "cli/rtl_available.hpp"

#include "host/chip_driver/chip_driver.hpp"
#include "golden/algorithms/fusion/register.hpp"
#include "golden/algorithms/method1/register.hpp"
#if WF_HAVE_RTL
#include "tb/cosim/rtl_host_chip.hpp"
#endif

namespace wf::cli {

void register_all_localizers() {
  static const bool done = [] {
    wf::golden::register_method1_localizers();
    wf::golden::register_method2_localizers();
    wf::host::register_fixed_localizers();
#if WF_HAVE_RTL
    wf::tb::register_rtl_localizers();  // --arith rtl; without the RTL, localize says what is missing
#endif
    return true;
  }();
  (void)done;
}

}  // namespace wf::cli
