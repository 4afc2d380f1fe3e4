#pragma once
// The dynamic increase factor of concrete's tensile strength (Malvar & Ross, ACI Materials
// Journal 95(6), 1998, their Eq. 3-4, a modification of the CEB-FIP Model Code's law to fit
// spall and split-tension tests up to about 150 / s):
//   DIF = (rate / rate_s)^delta            rate <= 1 / s,
//   DIF = b (rate / rate_s)^(1/3)          rate >  1 / s,
//   rate_s = 1e-6 / s,  delta = 1 / (1 + 8 f_c / f_c0),  f_c0 = 10 MPa,  log10 b = 6 delta - 2,
// with f_c the uniaxial compressive strength. Both branches meet at 1 / s (b 1e6^(1/3) =
// 1e6^delta). Below rate_s (and for compression) the factor is 1. The law is the tensile
// strength T(t) of Eq. 16 "at the current time step" (docs/model.md, "Rate of the tensile strength").
#include <algorithm>
#include <cmath>

namespace cdem {

struct TensileDif {
  double delta = 0;   ///< exponent below 1 / s
  double b = 0;       ///< factor above 1 / s
  double rate_cap = 0;///< strain rate beyond which the factor no longer grows, 1/s (0: none)

  /// The law for a concrete of compressive strength fc (Pa); the factor is held at its value at
  /// rate_cap above it.
  static TensileDif for_strength(double fc, double rate_cap = 0) {
    TensileDif d;
    d.delta = 1.0 / (1.0 + 8.0 * fc / 10e6);
    d.b = std::pow(10.0, 6.0 * d.delta - 2.0);
    d.rate_cap = rate_cap;
    return d;
  }
  /// The factor at a tensile strain rate (1/s); 1 at or below 1e-6 / s.
  double operator()(double rate) const {
    if (rate_cap > 0) rate = std::min(rate, rate_cap);
    if (!(rate > 1e-6)) return 1.0;
    const double r = rate / 1e-6;
    return rate <= 1.0 ? std::pow(r, delta) : b * std::cbrt(r);
  }
};

}  // namespace cdem
