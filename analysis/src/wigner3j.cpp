#include "granular/analysis/wigner3j.hpp"

#include <gsl/gsl_sf_coupling.h>

#include <cstdlib>

namespace granular::analysis {

double wigner3j(int l1, int l2, int l3, int m1, int m2, int m3) {
  return gsl_sf_coupling_3j(2 * l1, 2 * l2, 2 * l3, 2 * m1, 2 * m2, 2 * m3);
}

WignerW::WignerW(int l) : l_(l) {
  for (int m1 = -l; m1 <= l; ++m1)
    for (int m2 = -l; m2 <= l; ++m2) {
      const int m3 = -m1 - m2;
      if (std::abs(m3) > l) continue;
      const double s = wigner3j(l, l, l, m1, m2, m3);
      if (s != 0.0) terms_.push_back({m1 + l, m2 + l, m3 + l, s});
    }
}

double WignerW::operator()(const std::complex<double>* q) const {
  std::complex<double> sum = 0.0;
  for (const Term& t : terms_) sum += t.symbol * q[t.m1] * q[t.m2] * q[t.m3];
  return sum.real();
}

}  // namespace granular::analysis
