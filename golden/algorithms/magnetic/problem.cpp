#include "golden/algorithms/magnetic/problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace wf::golden::magnetic {

namespace {
constexpr double kPitchTolerance = 1.01;  // a pair is "adjacent" within 1 % of the grid pitch

// Dipole field of unit strength (bt = 1) at one sensor; returns false if the sensor is at the magnet.
inline bool unit_field(double px, double py, double pz, const Vec3& h, double* fx, double* fy, double* fz) {
  const double r2 = px * px + py * py + pz * pz;
  if (!(r2 > 0.0)) return false;
  const double inv_r = 1.0 / std::sqrt(r2);
  const double inv_r3 = inv_r * inv_r * inv_r;
  const double inv_r5 = inv_r3 * inv_r * inv_r;
  const double k = 3.0 * (h.x() * px + h.y() * py + h.z() * pz) * inv_r5;
  *fx = k * px - inv_r3 * h.x();
  *fy = k * py - inv_r3 * h.y();
  *fz = k * pz - inv_r3 * h.z();
  return true;
}
}  // namespace

std::vector<std::pair<int, int>> adjacent_pairs(const std::vector<Vec3>& positions) {
  const int n = static_cast<int>(positions.size());
  double pitch = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      pitch = std::min(pitch, (positions[static_cast<std::size_t>(i)] - positions[static_cast<std::size_t>(j)]).norm());
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if ((positions[static_cast<std::size_t>(i)] - positions[static_cast<std::size_t>(j)]).norm() <=
          pitch * kPitchTolerance)
        pairs.emplace_back(i, j);
  return pairs;
}

Problem::Problem(const std::vector<Vec3>& sensors_m, const std::vector<Vec3>& meas_T,
                 const std::vector<bool>& active, PairMode mode)
    : mode_(mode) {
  if (sensors_m.size() != meas_T.size() || sensors_m.size() != active.size())
    throw std::invalid_argument("magnetic::Problem: sensor, measurement and mask sizes differ");
  std::vector<Vec3> pos, meas;
  for (std::size_t i = 0; i < sensors_m.size(); ++i) {
    if (!active[i]) continue;
    pos.push_back(sensors_m[i]);
    meas.push_back(meas_T[i]);
  }
  if (mode_ == PairMode::kAll && !meas.empty()) {
    Vec3 mean = Vec3::Zero();
    for (const auto& m : meas) mean += m;
    mean /= static_cast<double>(meas.size());
    for (auto& m : meas) m -= mean;
  }
  for (std::size_t i = 0; i < pos.size(); ++i) {
    sx_.push_back(pos[i].x());
    sy_.push_back(pos[i].y());
    sz_.push_back(pos[i].z());
    mx_.push_back(meas[i].x());
    my_.push_back(meas[i].y());
    mz_.push_back(meas[i].z());
  }
  if (mode_ == PairMode::kAdjacent) pairs_ = adjacent_pairs(pos);
  // Cost of a zero model: the measured differential signal.
  const double n = static_cast<double>(pos.size());
  if (mode_ == PairMode::kAll) {
    double s = 0.0;
    for (std::size_t i = 0; i < pos.size(); ++i) s += mx_[i] * mx_[i] + my_[i] * my_[i] + mz_[i] * mz_[i];
    measurement_cost_ = n * s;
  } else {
    double s = 0.0;
    for (const auto& [i, j] : pairs_) {
      const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
      const double dx = mx_[a] - mx_[b], dy = my_[a] - my_[b], dz = mz_[a] - mz_[b];
      s += dx * dx + dy * dy + dz * dz;
    }
    measurement_cost_ = s;
  }
}

int Problem::residual_count() const {
  return mode_ == PairMode::kAll ? 3 * active_count() : 3 * static_cast<int>(pairs_.size());
}

int Problem::pair_count() const {
  const int n = active_count();
  return mode_ == PairMode::kAll ? n * (n - 1) / 2 : static_cast<int>(pairs_.size());
}

double Problem::cost(const Vec3& p_m, const Vec3& h, double bt_Tm3) const {
  const std::size_t n = sx_.size();
  if (mode_ == PairMode::kAll) {
    // cost = N sum |d_i|^2 - |sum d_i|^2 with d_i = m_i - f_i and sum m_i = 0 (centred).
    double sd2 = 0.0, sfx = 0.0, sfy = 0.0, sfz = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      double fx, fy, fz;
      if (!unit_field(sx_[i] - p_m.x(), sy_[i] - p_m.y(), sz_[i] - p_m.z(), h, &fx, &fy, &fz))
        return std::numeric_limits<double>::infinity();
      fx *= bt_Tm3;
      fy *= bt_Tm3;
      fz *= bt_Tm3;
      const double dx = mx_[i] - fx, dy = my_[i] - fy, dz = mz_[i] - fz;
      sd2 += dx * dx + dy * dy + dz * dz;
      sfx += fx;
      sfy += fy;
      sfz += fz;
    }
    return static_cast<double>(n) * sd2 - (sfx * sfx + sfy * sfy + sfz * sfz);
  }
  std::array<double, 3> f[kMaxAdjacentSensors];
  if (n > kMaxAdjacentSensors) throw std::length_error("magnetic::Problem: adjacent mode supports at most 64 sensors");
  for (std::size_t i = 0; i < n; ++i) {
    if (!unit_field(sx_[i] - p_m.x(), sy_[i] - p_m.y(), sz_[i] - p_m.z(), h, &f[i][0], &f[i][1], &f[i][2]))
      return std::numeric_limits<double>::infinity();
  }
  double c = 0.0;
  for (const auto& [i, j] : pairs_) {
    const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
    const double dx = (mx_[a] - mx_[b]) - bt_Tm3 * (f[a][0] - f[b][0]);
    const double dy = (my_[a] - my_[b]) - bt_Tm3 * (f[a][1] - f[b][1]);
    const double dz = (mz_[a] - mz_[b]) - bt_Tm3 * (f[a][2] - f[b][2]);
    c += dx * dx + dy * dy + dz * dz;
  }
  return c;
}

double Problem::cost_profiled(const Vec3& p_m, const Vec3& h, double* bt_out) const {
  const std::size_t n = sx_.size();
  // cost(bt) = M - 2 bt U + bt^2 G, minimized at bt = U / G, cost = M - U^2 / G.
  double U = 0.0, G = 0.0;
  if (mode_ == PairMode::kAll) {
    double sg2 = 0.0, sgx = 0.0, sgy = 0.0, sgz = 0.0, smg = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      double gx, gy, gz;
      if (!unit_field(sx_[i] - p_m.x(), sy_[i] - p_m.y(), sz_[i] - p_m.z(), h, &gx, &gy, &gz))
        return std::numeric_limits<double>::infinity();
      sg2 += gx * gx + gy * gy + gz * gz;
      sgx += gx;
      sgy += gy;
      sgz += gz;
      smg += mx_[i] * gx + my_[i] * gy + mz_[i] * gz;
    }
    const double nn = static_cast<double>(n);
    U = nn * smg;
    G = nn * sg2 - (sgx * sgx + sgy * sgy + sgz * sgz);
  } else {
    std::array<double, 3> g[kMaxAdjacentSensors];
    if (n > kMaxAdjacentSensors) throw std::length_error("magnetic::Problem: adjacent mode supports at most 64 sensors");
    for (std::size_t i = 0; i < n; ++i)
      if (!unit_field(sx_[i] - p_m.x(), sy_[i] - p_m.y(), sz_[i] - p_m.z(), h, &g[i][0], &g[i][1], &g[i][2]))
        return std::numeric_limits<double>::infinity();
    for (const auto& [i, j] : pairs_) {
      const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
      const double gx = g[a][0] - g[b][0], gy = g[a][1] - g[b][1], gz = g[a][2] - g[b][2];
      U += (mx_[a] - mx_[b]) * gx + (my_[a] - my_[b]) * gy + (mz_[a] - mz_[b]) * gz;
      G += gx * gx + gy * gy + gz * gz;
    }
  }
  if (!(G > 0.0)) return std::numeric_limits<double>::infinity();
  if (bt_out != nullptr) *bt_out = U / G;
  return std::max(0.0, measurement_cost_ - U * U / G);
}

void Problem::residuals(const MagnetPose& pose, ResidualJacobian* out, bool with_jacobian) const {
  const int n = active_count();
  std::vector<DipoleJacobian> f(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec3 s(sx_[k], sy_[k], sz_[k]);
    if (with_jacobian) {
      f[k] = dipole_field_jacobian(s, pose.p_m, pose.h, pose.bt_Tm3);
    } else {
      f[k].b_T = dipole_field(s, pose.p_m, pose.h, pose.bt_Tm3);
    }
  }
  const int rows = residual_count();
  out->r.resize(rows);
  if (with_jacobian) out->J.resize(rows, 7);
  // Jacobian row block of sensor i's model field (3 x 7); bt column is f / bt.
  auto field_block = [&](std::size_t i) {
    Eigen::Matrix<double, 3, 7> b;
    b.leftCols<3>() = f[i].d_pos;
    b.middleCols<3>(3) = f[i].d_h;
    b.col(6) = pose.bt_Tm3 != 0.0 ? Vec3(f[i].b_T / pose.bt_Tm3) : Vec3::Zero();
    return b;
  };
  if (mode_ == PairMode::kAll) {
    const double sq = std::sqrt(static_cast<double>(n));
    Vec3 mean_f = Vec3::Zero();
    for (const auto& fi : f) mean_f += fi.b_T;
    mean_f /= static_cast<double>(n);
    Eigen::Matrix<double, 3, 7> mean_j = Eigen::Matrix<double, 3, 7>::Zero();
    if (with_jacobian) {
      for (std::size_t i = 0; i < f.size(); ++i) mean_j += field_block(i);
      mean_j /= static_cast<double>(n);
    }
    for (std::size_t i = 0; i < f.size(); ++i) {
      const Vec3 m(mx_[i], my_[i], mz_[i]);
      out->r.segment<3>(static_cast<Eigen::Index>(3 * i)) = sq * (m - (f[i].b_T - mean_f));
      if (with_jacobian) out->J.middleRows<3>(static_cast<Eigen::Index>(3 * i)) = -sq * (field_block(i) - mean_j);
    }
    return;
  }
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const auto a = static_cast<std::size_t>(pairs_[k].first), b = static_cast<std::size_t>(pairs_[k].second);
    const Vec3 dm(mx_[a] - mx_[b], my_[a] - my_[b], mz_[a] - mz_[b]);
    out->r.segment<3>(static_cast<Eigen::Index>(3 * k)) = dm - (f[a].b_T - f[b].b_T);
    if (with_jacobian) out->J.middleRows<3>(static_cast<Eigen::Index>(3 * k)) = -(field_block(a) - field_block(b));
  }
}

}  // namespace wf::golden::magnetic
