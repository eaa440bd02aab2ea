#pragma once
// Camera settings that count the wall exactly, shared by the sensor and error-mechanism tests.
#include "golden/testbed/cameras.hpp"

namespace wf::golden::test {

/// `count` cameras with no scale error, slip or count noise: they see the wall's displacement exactly.
inline CameraSettings exact_camera(int count) {
  CameraSettings s;
  s.count = count;
  s.scale_error_rms = 0.0;
  s.slip_mean = 0.0;
  s.slip_rms = 0.0;
  s.noise_counts_rms = 0.0;
  return s;
}

}  // namespace wf::golden::test
