// 128-bit integer aliases for full-precision intermediates (GCC/Clang extension, kept pedantic-quiet).
#pragma once

#include <cstdint>

namespace wf::fx {

/// Signed 128-bit integer: raw storage of exact sums/products wider than 64 bits.
__extension__ typedef __int128 i128;
/// Unsigned 128-bit integer: modular shifts and masks on i128 values.
__extension__ typedef unsigned __int128 u128;

}  // namespace wf::fx
