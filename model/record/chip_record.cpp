// Flattening the chip I/O record to its field list and back (fields.def order).
#include "model/record/chip_record.hpp"

#include "model/formats/cast.hpp"

#include <stdexcept>
#include <string>

namespace wf::model {

std::array<std::int64_t, kFieldCount> flatten(const ChipRecord& r) {
  std::array<std::int64_t, kFieldCount> v{};
  int k = 0;
#define WF_FIELD(N, F, D, M) v[k++] = r.M;
#include "model/formats/fields.def"
#undef WF_FIELD
  return v;
}

ChipRecord unflatten(const std::array<std::int64_t, kFieldCount>& v) {
  for (int k = 0; k < kFieldCount; ++k) {
    if (!fits(v[k], *kFields[k].format)) {
      throw std::invalid_argument(std::string("record field ") + kFields[k].name + " = " + std::to_string(v[k]) +
                                  " does not fit format " + kFields[k].format->name);
    }
  }
  ChipRecord r;
  int k = 0;
#define WF_FIELD(N, F, D, M) r.M = v[k++];
#include "model/formats/fields.def"
#undef WF_FIELD
  return r;
}

}  // namespace wf::model
