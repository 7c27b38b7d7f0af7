#pragma once
// Special functions behind the Monte Carlo statistics: log-gamma and log-beta, the
// regularized incomplete beta and gamma functions and their consequences (Student t,
// binomial, chi-square and Kolmogorov distributions). Plain double code, thread-safe (no
// global state: std::lgamma's signgam is avoided). Arguments outside the stated domains
// give NaN.

namespace sixdof {

/// ln Gamma(x) for x > 0. For x >= 10 Stirling's series (x - 1/2) ln x - x + ln(2 pi)/2 +
/// sum_k B_2k / (2k (2k-1) x^(2k-1)) to the x^-15 term (error < 1e-17); below 10 the
/// recurrence Gamma(x) = Gamma(x + m) / (x (x+1) ... (x+m-1)). Absolute error ~ 4e-15.
double LogGamma(double x);

/// ln B(a, b) = ln Gamma(a) + ln Gamma(b) - ln Gamma(a + b), a, b > 0. When a or b >= 10 the
/// Stirling remainders are combined as in R's lbeta (after TOMS 708) so that large lgamma
/// values do not cancel.
double LogBeta(double a, double b);

/// Regularized incomplete beta I_x(a, b) = B(x; a, b) / B(a, b), a, b > 0, x in [0, 1].
/// Continued fraction of Numerical Recipes (Press et al., 3rd ed., section 6.4, eq. 6.4.5)
/// evaluated with the modified Lentz method, for x < (a+1)/(a+b+2), else through
/// I_x(a, b) = 1 - I_{1-x}(b, a). The prefactor x^a (1-x)^b / B(a, b) is formed as in
/// DiDonato & Morris (TOMS 708, brcomp) for a, b >= 10. Relative accuracy ~1e-15 for
/// moderate a, b and ~1e-14 with both up to 1e5 (binomial use); with one parameter small
/// and the other huge it degrades about in proportion (4e-11 at a = 5e5, b = 1/2, near the
/// switch point, where the fraction converges slowly).
double RegularizedIncompleteBeta(double a, double b, double x);

/// The x in [0, 1] with I_x(a, b) = p. Newton's method on ln I_x(a, b) - ln p in the logit
/// s = ln(x / (1 - x)) (so that x and 1 - x are both exact; ln I is concave in s, the beta
/// law being log-concave there); for p > 1/2 the same on I_{1-x}(b, a) = 1 - p. p = 0 gives
/// 0, p = 1 gives 1. The root is found to ~1e-15 relative in s; x then carries the
/// conditioning of I (and, near 1, the double spacing of x itself).
double InverseRegularizedIncompleteBeta(double a, double b, double p);

/// Regularized lower incomplete gamma P(a, x) = gamma(a, x) / Gamma(a), a > 0, x >= 0:
/// series for x < a + 1, Lentz continued fraction otherwise (Numerical Recipes section 6.2).
double RegularizedGammaP(double a, double x);

/// Regularized upper incomplete gamma Q(a, x) = 1 - P(a, x), computed directly (no
/// cancellation) in the continued-fraction region x >= a + 1.
double RegularizedGammaQ(double a, double x);

/// Student t distribution function with nu > 0 degrees of freedom:
/// P(T <= t) = 1 - I_x(nu/2, 1/2) / 2 for t >= 0, with x = nu / (nu + t^2), and by symmetry
/// for t < 0 (Abramowitz & Stegun 26.7.1 / 26.5.27). Both tails keep full relative accuracy.
double StudentTCdf(double t, double nu);

/// Student t quantile: the t with StudentTCdf(t, nu) = p, p in [0, 1] (0 -> -inf, 1 -> +inf,
/// and +/-inf when |t| would exceed DBL_MAX). Newton's method on ln(tail probability) in the
/// variable ln t, started from the normal quantile with the Cornish-Fisher correction of
/// Abramowitz & Stegun 26.7.5; ~1e-15 relative for nu <= 1e3 (e.g. t_{0.975, 9} =
/// 2.2621571627982), 3e-11 at nu = 1e6 (see RegularizedIncompleteBeta). For nu > 1e10 that
/// correction alone is used (error < 1e-18).
double StudentTQuantile(double p, double nu);

/// Binomial distribution function P(B <= k) for B ~ Binomial(n, p), p in [0, 1]:
/// I_{1-p}(n - k, k + 1) for 0 <= k < n (A&S 26.5.24), 0 for k < 0, 1 for k >= n.
double BinomialCdf(long k, long n, double p);

/// Binomial upper tail P(B >= k) = I_p(k, n - k + 1) for 1 <= k <= n (no cancellation),
/// 1 for k <= 0, 0 for k > n.
double BinomialUpperTail(long k, long n, double p);

/// Chi-square survival function P(X > x) for dof > 0 degrees of freedom: Q(dof/2, x/2).
double ChiSquareSurvival(double x, double dof);

/// Kolmogorov distribution survival function Q_KS(lambda) = P(K > lambda) =
/// 2 sum_{j>=1} (-1)^(j-1) exp(-2 j^2 lambda^2) for lambda >= 1.18, and
/// 1 - sqrt(2 pi)/lambda sum_{j>=1} exp(-(2j-1)^2 pi^2 / (8 lambda^2)) below (Numerical
/// Recipes 3rd ed. section 6.14.12; both truncations < 1e-16). Q_KS(1.3581) = 0.05.
double KolmogorovSurvival(double lambda);

}  // namespace sixdof
