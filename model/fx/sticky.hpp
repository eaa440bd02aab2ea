// Sticky status flags: accumulate what casts did, as the chip's overflow/rounding status bits.
#pragma once

#include "model/fx/fixed.hpp"
#include "model/fx/quantize.hpp"

namespace wf::fx {

/// Sticky accumulation of cast flags; once set, a flag stays set until clear().
class sticky_flags {
 public:
  /// Records r's flags and returns its value, so a cast reads `y = st.take(fx::cast_report<Y>(x))`.
  template <class T>
  constexpr T take(const report<T>& r) noexcept {
    flags_ |= r.flags;
    return r.value;
  }
  /// Records flags directly.
  constexpr void record(const cast_flags& f) noexcept { flags_ |= f; }
  /// The accumulated flags.
  constexpr const cast_flags& flags() const noexcept { return flags_; }
  /// Clears every flag.
  constexpr void clear() noexcept { flags_ = {}; }

 private:
  cast_flags flags_{};
};

}  // namespace wf::fx
