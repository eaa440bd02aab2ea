// Umbrella header of the fx library: fixed-point types with SystemC sc_fixed semantics (docs/fx.md).
#pragma once

#include "model/fx/convert.hpp"  // IWYU pragma: export
#include "model/fx/dyn.hpp"      // IWYU pragma: export
#include "model/fx/fixed.hpp"    // IWYU pragma: export
#include "model/fx/format.hpp"   // IWYU pragma: export
#include "model/fx/modes.hpp"    // IWYU pragma: export
#include "model/fx/quantize.hpp" // IWYU pragma: export
#include "model/fx/sticky.hpp"   // IWYU pragma: export
