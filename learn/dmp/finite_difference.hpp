#pragma once
// Derivatives of sampled signals on any (also non-uniform) time grid: five-point Lagrange
// stencils (Fornberg's weights), centred inside and one-sided at the ends. At 30 Hz a backward or
// three-point difference costs the DMP fit most of its accuracy (dmp.md, pitfalls); five points
// are fourth-order accurate for the first derivative on a uniform grid.
#include <array>
#include <span>
#include <vector>

#include "core/geometry/types.hpp"

namespace mimic {

class Differentiator {
 public:
  // Needs at least 3 strictly increasing times; uses min(5, n) points per stencil.
  explicit Differentiator(std::span<const double> t);
  std::size_t size() const { return first_.size(); }
  // out[i] = d^order x / dt^order at t[i]; order 1 or 2.
  void apply(std::span<const double> x, std::span<double> out, int order) const;
  // Same for one coordinate of strided data (e.g. component c of a vector of Vec3).
  template <class Get>
  double at(std::size_t i, int order, Get&& get) const {
    const auto& w = order == 1 ? d1_[i] : d2_[i];
    double s = 0;
    for (std::size_t k = 0; k < width_; ++k) s += w[k] * get(first_[i] + k);
    return s;
  }

 private:
  std::size_t width_ = 0;
  std::vector<std::size_t> first_;
  std::vector<std::array<double, 5>> d1_, d2_;
};

// World-frame angular velocity w = 2 q' q* at each sample of hemisphere-continuous unit
// quaternions, q' by the same five-point stencils (per unit of whatever `d` was built on).
std::vector<Vec3> angular_velocities(const Differentiator& d, std::span<const Quat> q);

}  // namespace mimic
