#pragma once
// The standard normal distribution: density, distribution function and quantile, in plain
// double precision. Self-contained (no other sixdof header) so that the Monte Carlo sampler
// and the statistics can both use it.

namespace sixdof {

/// Standard normal density phi(z) = exp(-z^2/2) / sqrt(2 pi).
double NormalPdf(double z);

/// Standard normal distribution function Phi(z) = P(Z <= z) = 0.5 erfc(-z / sqrt(2)).
/// Computed with W. J. Cody's rational Chebyshev approximations (Cody 1969, "Rational
/// Chebyshev approximations for the error function", Math. Comp. 23, 631-637; the ANORM
/// routine of TOMS Algorithm 715, as used by R's pnorm), with the exp(-z^2/2) factor split
/// as exp(-zh^2/2) exp(-(z-zh)(z+zh)/2), zh = trunc(16 z)/16, so the lower tail keeps full
/// relative precision (about 1e-15) down to z = -37.5, below which it underflows to 0.
/// For z > 0 the result is 1 - (upper tail) rounded to double, so the upper tail itself is
/// only resolved to an absolute 1.1e-16: use 1 - Phi(z) = Phi(-z) when the tail matters.
/// NaN gives NaN; -inf gives 0, +inf gives 1.
double NormalCdf(double z);

/// Standard normal quantile Phi^{-1}(p): Wichura's Algorithm AS 241 (PPND16, Applied
/// Statistics 37 (1988) 477-484), relative accuracy about 1e-16 over the whole range.
/// p must lie in [0, 1]: p = 0 gives -inf, p = 1 gives +inf, p outside [0, 1] or NaN gives
/// NaN. For p > 0.5 the quantile is computed from 1 - p, which is exact in double.
double NormalQuantile(double p);

}  // namespace sixdof
