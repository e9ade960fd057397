#include "granular/analysis/rdf.hpp"

#include "granular/analysis/slab_volume.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace granular::analysis {

Rdf::Rdf(double radius, double r_star_max, int bins)
    : radius_(radius), r_max_(r_star_max * radius), dr_(r_star_max * radius / bins),
      pairs_(static_cast<std::size_t>(bins), 0.0), ideal_(static_cast<std::size_t>(bins), 0.0) {
  if (!(radius > 0) || !(r_star_max > 0) || bins < 1)
    throw std::invalid_argument("rdf: radius, r_star_max and bins must be positive");
}

void Rdf::add_frame(const Positions& x, const Box& box, double zlo, double zhi) {
  const bool slab = !box.periodic[2];
  for (int k = 0; k < 3; ++k)
    if (box.periodic[k] && r_max_ > 0.5 * box.length[k])
      throw std::invalid_argument("rdf: r_max = " + std::to_string(r_max_) +
                                  " exceeds half the periodic side " + std::to_string(box.length[k]));
  if (slab && !(zhi > zlo)) throw std::invalid_argument("rdf: slab needs zhi > zlo");
  if (!box.periodic[0] || !box.periodic[1])
    throw std::invalid_argument("rdf: x and y must be periodic");

  const long n = x.rows();
  if (n < 2) return;
  const int bins = static_cast<int>(pairs_.size());
  const double rmax2 = r_max_ * r_max_;

  // Pair counts: each unordered pair once, credited to both centres. Plain
  // arrays and nearbyint keep the inner loop vectorisable.
  std::array<std::vector<double>, 3> c;
  std::array<double, 3> len{}, inv{};
  for (int k = 0; k < 3; ++k) {
    c[k].resize(static_cast<std::size_t>(n));
    for (long i = 0; i < n; ++i) c[k][static_cast<std::size_t>(i)] = x(i, k);
    len[k] = box.periodic[k] ? box.length[k] : 0.0;
    inv[k] = box.periodic[k] ? 1.0 / box.length[k] : 0.0;
  }
  const double inv_dr = 1.0 / dr_;
  for (long i = 0; i < n; ++i) {
    const auto si = static_cast<std::size_t>(i);
    for (long j = i + 1; j < n; ++j) {
      const auto sj = static_cast<std::size_t>(j);
      double r2 = 0;
      for (int k = 0; k < 3; ++k) {
        double d = c[k][sj] - c[k][si];
        d -= len[k] * std::nearbyint(d * inv[k]);
        r2 += d * d;
      }
      if (r2 >= rmax2) continue;
      const int b = static_cast<int>(std::sqrt(r2) * inv_dr);
      if (b < bins) pairs_[static_cast<std::size_t>(b)] += 2.0;
    }
  }

  // Ideal-gas expectation: density of the other N - 1 grains times the shell volume.
  const double volume = slab ? box.length[0] * box.length[1] * (zhi - zlo) : box.volume();
  const double density = static_cast<double>(n - 1) / volume;
  for (int b = 0; b < bins; ++b) {
    const double r1 = b * dr_, r2 = (b + 1) * dr_;
    double sum = 0.0;
    const double full = 4.0 / 3.0 * std::numbers::pi * (r2 * r2 * r2 - r1 * r1 * r1);
    if (slab) {
      for (long i = 0; i < n; ++i) {
        const double z = x(i, 2);
        sum += (z - zlo >= r2 && zhi - z >= r2) ? full : shell_volume_in_slab(r1, r2, z, zlo, zhi);
      }
    } else {
      sum = static_cast<double>(n) * full;
    }
    ideal_[static_cast<std::size_t>(b)] += density * sum;
  }
  centres_ += n;
  ++frames_;
}

RdfResult Rdf::result() const {
  RdfResult out;
  out.frames = frames_;
  const std::size_t bins = pairs_.size();
  out.r_star.resize(bins);
  out.g.assign(bins, 0.0);
  out.mean_count.assign(bins, 0.0);
  for (std::size_t b = 0; b < bins; ++b) {
    out.r_star[b] = (static_cast<double>(b) + 0.5) * dr_ / radius_;
    if (ideal_[b] > 0) out.g[b] = pairs_[b] / ideal_[b];
    if (centres_ > 0) out.mean_count[b] = pairs_[b] / static_cast<double>(centres_);
  }
  return out;
}

double contact_value(const RdfResult& rdf, double contact, double width) {
  double n = 0, su = 0, sv = 0, suu = 0, suv = 0;
  for (std::size_t b = 0; b < rdf.r_star.size(); ++b) {
    const double u = rdf.r_star[b] - contact;
    if (u <= 0 || u > width) continue;
    n += 1;
    su += u;
    sv += rdf.g[b];
    suu += u * u;
    suv += u * rdf.g[b];
  }
  const double det = n * suu - su * su;
  if (n < 2 || det <= 0) return std::numeric_limits<double>::quiet_NaN();
  return (sv * suu - su * suv) / det;  // the intercept at u = 0
}

}  // namespace granular::analysis
