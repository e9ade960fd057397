#pragma once
// Wigner 3j symbols (exact, from GSL) and the third-order invariant W_l built on them.
#include <complex>
#include <vector>

namespace granular::analysis {

// (l1 l2 l3; m1 m2 m3) for integer arguments (GSL takes doubled ones).
double wigner3j(int l1, int l2, int l3, int m1, int m2, int m3);

// W_l = sum over m1 + m2 + m3 = 0 of (l l l; m1 m2 m3) q_m1 q_m2 q_m3, with the
// symbols tabulated once for one l.
class WignerW {
 public:
  explicit WignerW(int l);
  int l() const { return l_; }
  // q[m + l] for m = -l..l; the result is real when q_{-m} = (-1)^m q_m*.
  double operator()(const std::complex<double>* q) const;

 private:
  struct Term {
    int m1, m2, m3;
    double symbol;
  };
  int l_;
  std::vector<Term> terms_;
};

}  // namespace granular::analysis
