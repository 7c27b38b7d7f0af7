#include "sixdof/montecarlo/special_functions.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sixdof/montecarlo/normal.h"

namespace sixdof {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kTiny = 1e-300;                                 // Lentz's guard against 0
constexpr double kLnSqrt2Pi = 0.918938533204672741780329736406;  // ln(2 pi) / 2
constexpr double kPi = 3.14159265358979323846264338328;
constexpr int kMaxIterations = 1000000;

/// Stirling remainder ln Gamma(x) - [(x - 1/2) ln x - x + ln(2 pi)/2], x >= 10.
double StirlingRemainder(double x) {
  // B_2k / (2k (2k - 1)), k = 1 .. 8
  static constexpr double c[8] = {1.0 / 12.0,    -1.0 / 360.0,      1.0 / 1260.0,
                                  -1.0 / 1680.0, 1.0 / 1188.0,      -691.0 / 360360.0,
                                  1.0 / 156.0,   -3617.0 / 122400.0};
  const double r = 1.0 / (x * x);
  double sum = c[7];
  for (int k = 6; k >= 0; --k) sum = sum * r + c[k];
  return sum / x;
}

/// ln(x^a e^-x / Gamma(a)); for a >= 10 as -a (d - ln(1 + d)) + ln(a / (2 pi)) / 2 - corr(a),
/// d = (x - a) / a, which avoids the cancellation of -x + a ln x against ln Gamma(a).
double LogGammaPrefactor(double a, double x) {
  if (a < 10.0) return -x + a * std::log(x) - LogGamma(a);
  const double d = (x - a) / a;
  const double ln_ratio = std::fabs(d) < 0.5 ? std::log1p(d) : std::log(x / a);
  return -a * (d - ln_ratio) + 0.5 * std::log(a) - kLnSqrt2Pi - StirlingRemainder(a);
}

/// ln of the prefactor x^a y^b / B(a, b), y = 1 - x given separately.
double LogBetaPrefactor(double a, double b, double x, double y) {
  if (std::min(a, b) < 10.0) {
    const double lx = x <= 0.5 ? std::log(x) : std::log1p(-y);
    const double ly = y <= 0.5 ? std::log(y) : std::log1p(-x);
    return a * lx + b * ly - LogBeta(a, b);
  }
  // TOMS 708 brcomp: with x0 = a/(a+b), a ln(x/x0) + b ln(y/y0) = a [log1p(dx) - dx] +
  // b [log1p(dy) - dy] exactly (a dx + b dy = 0), and ln B expanded by Stirling.
  const double s = a + b;
  const double x0 = a / s;
  const double y0 = b / s;
  const double dx = (x - x0) / x0;
  const double dy = (y - y0) / y0;
  const double corr = StirlingRemainder(a) + StirlingRemainder(b) - StirlingRemainder(s);
  const double lx = std::fabs(dx) < 0.5 ? std::log1p(dx) : std::log(x / x0);
  const double ly = std::fabs(dy) < 0.5 ? std::log1p(dy) : std::log(y / y0);
  return a * (lx - dx) + b * (ly - dy) + 0.5 * std::log(x0 * y0 * s) - kLnSqrt2Pi - corr;
}

/// Continued fraction for I_x(a, b) (Numerical Recipes betacf, modified Lentz).
double BetaContinuedFraction(double a, double b, double x) {
  const double qab = a + b;
  const double qap = a + 1.0;
  const double qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m < kMaxIterations; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1.0) <= kEps) break;
  }
  return h;
}

/// I_x(a, b) with both x and y = 1 - x supplied (so either can be small and exact).
double IncompleteBeta(double a, double b, double x, double y) {
  if (x <= 0.0) return 0.0;
  if (y <= 0.0) return 1.0;
  const double front = std::exp(LogBetaPrefactor(a, b, x, y));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * BetaContinuedFraction(a, b, x) / a;
  return 1.0 - front * BetaContinuedFraction(b, a, y) / b;
}

/// ln I_x(a, b) without underflow for tiny I (same branches as IncompleteBeta).
double LogIncompleteBeta(double a, double b, double x, double y) {
  if (x <= 0.0) return -kInf;
  if (y <= 0.0) return 0.0;
  const double ln_front = LogBetaPrefactor(a, b, x, y);
  if (x < (a + 1.0) / (a + b + 2.0)) return ln_front + std::log(BetaContinuedFraction(a, b, x) / a);
  return std::log1p(-std::exp(ln_front) * BetaContinuedFraction(b, a, y) / b);
}

/// The logit s = ln(x / (1 - x)) of the x with I_x(a, b) = p, p <= 1/2, by Newton's method
/// on g(s) = ln I - ln p (x and 1 - x both exact from s). g is concave and increasing (the
/// beta law is log-concave in s), so after the first step the iterates approach the root
/// monotonically from below; dg/ds = x^a (1-x)^b / (B(a, b) I).
double InverseBetaLogit(double a, double b, double p) {
  const double lnp = std::log(p);
  // Start from the small-x asymptote I_x ~ x^a / (a B(a, b)) when it lies below x = 1/2.
  const double ln_x0 = (lnp + std::log(a) + LogBeta(a, b)) / a;
  double s = ln_x0 < -0.7 ? ln_x0 - std::log1p(-std::exp(ln_x0)) : 0.0;
  for (int it = 0; it < 2000; ++it) {
    const double ln_x = s < 0.0 ? s - std::log1p(std::exp(s)) : -std::log1p(std::exp(-s));
    const double x = std::exp(ln_x);
    const double y = std::exp(ln_x - s);
    const double ln_i = LogIncompleteBeta(a, b, x, y);
    if (!std::isfinite(ln_i)) {  // x underflowed: the root lies above
      s += std::max(1.0, 0.5 * std::fabs(s));
      continue;
    }
    const double slope = std::exp(LogBetaPrefactor(a, b, x, y) - ln_i);
    const double step = std::clamp((ln_i - lnp) / slope, -50.0, 50.0);
    s -= step;
    if (std::fabs(step) <= 4.0 * kEps * std::max(1.0, std::fabs(s))) break;
  }
  return s;
}

/// 1 / (1 + e^-s) without overflow.
double Logistic(double s) {
  return s < 0.0 ? std::exp(s - std::log1p(std::exp(s))) : 1.0 / (1.0 + std::exp(-s));
}

/// ln P(T > e^v) for nu degrees of freedom, with x = nu / (nu + t^2) = r^2 / (1 + r^2),
/// r = sqrt(nu) / t, handled in logarithms so that t up to DBL_MAX (x below DBL_MIN) works.
double LogStudentTUpperTail(double v, double nu) {
  const double a = 0.5 * nu;
  const double ln_r2 = std::log(nu) - 2.0 * v;
  const double ln_y = ln_r2 < 700.0 ? -std::log1p(std::exp(ln_r2)) : -ln_r2;  // ln(1 / (1 + r^2))
  const double ln_x = ln_r2 + ln_y;
  if (ln_x < -46.0) {  // x < 1e-20: I_x(a, 1/2) = x^a / (a B) (1 + a x / (2 (a + 1)) + O(x^2))
    return std::log(0.5) + a * ln_x - std::log(a) - LogBeta(a, 0.5) +
           std::log1p(0.5 * a / (a + 1.0) * std::exp(ln_x));
  }
  return std::log(0.5 * IncompleteBeta(a, 0.5, std::exp(ln_x), std::exp(ln_y)));
}

/// ln(t f(t)) at t = e^v, f the Student t density: f = x^((nu+1)/2) / (sqrt(nu) B(nu/2, 1/2)).
double LogStudentTDensityTimesT(double v, double nu) {
  const double ln_r2 = std::log(nu) - 2.0 * v;
  const double ln_y = ln_r2 < 700.0 ? -std::log1p(std::exp(ln_r2)) : -ln_r2;
  return v - LogBeta(0.5 * nu, 0.5) - 0.5 * std::log(nu) + 0.5 * (nu + 1.0) * (ln_r2 + ln_y);
}

/// P(T > t) for t >= 0.
double StudentTUpperTail(double t, double nu) {
  if (t == 0.0) return 0.5;
  return std::exp(LogStudentTUpperTail(std::log(t), nu));
}

/// Normal quantile of the upper tail with the Cornish-Fisher terms (A&S 26.7.5).
double CornishFisherT(double tail, double nu) {
  const double z = -NormalQuantile(tail);
  const double z2 = z * z;
  return z + z * (z2 + 1.0) / (4.0 * nu) + z * ((5.0 * z2 + 16.0) * z2 + 3.0) / (96.0 * nu * nu);
}

}  // namespace

double LogGamma(double x) {
  if (!(x > 0.0)) return kNaN;
  if (std::isinf(x)) return kInf;
  double shift = 0.0;
  double prod = 1.0;
  while (x < 10.0) {
    prod *= x;
    x += 1.0;
  }
  if (prod != 1.0) shift = std::log(prod);
  return (x - 0.5) * std::log(x) - x + kLnSqrt2Pi + StirlingRemainder(x) - shift;
}

double LogBeta(double a, double b) {
  if (!(a > 0.0 && b > 0.0)) return kNaN;
  const double p = std::min(a, b);
  const double q = std::max(a, b);
  if (p >= 10.0) {
    const double corr = StirlingRemainder(p) + StirlingRemainder(q) - StirlingRemainder(p + q);
    return -0.5 * std::log(q) + kLnSqrt2Pi + corr + (p - 0.5) * std::log(p / (p + q)) +
           q * std::log1p(-p / (p + q));
  }
  if (q >= 10.0) {
    const double corr = StirlingRemainder(q) - StirlingRemainder(p + q);
    return LogGamma(p) + corr + p - p * std::log(p + q) + (q - 0.5) * std::log1p(-p / (p + q));
  }
  return LogGamma(p) + LogGamma(q) - LogGamma(p + q);
}

double RegularizedIncompleteBeta(double a, double b, double x) {
  if (!(a > 0.0 && b > 0.0 && x >= 0.0 && x <= 1.0)) return kNaN;
  return IncompleteBeta(a, b, x, 1.0 - x);
}

double InverseRegularizedIncompleteBeta(double a, double b, double p) {
  if (!(a > 0.0 && b > 0.0 && p >= 0.0 && p <= 1.0)) return kNaN;
  if (p == 0.0) return 0.0;
  if (p == 1.0) return 1.0;
  // For p > 1/2 solve I_{1-x}(b, a) = 1 - p (exact) for the logit of 1 - x, i.e. -logit(x).
  return p <= 0.5 ? Logistic(InverseBetaLogit(a, b, p))
                  : Logistic(-InverseBetaLogit(b, a, 1.0 - p));
}

double RegularizedGammaP(double a, double x) {
  if (!(a > 0.0 && x >= 0.0)) return kNaN;
  if (x == 0.0) return 0.0;
  if (x >= a + 1.0) return 1.0 - RegularizedGammaQ(a, x);
  const double ln_front = LogGammaPrefactor(a, x);
  double ap = a;
  double del = 1.0 / a;
  double sum = del;
  for (int n = 0; n < kMaxIterations; ++n) {
    ap += 1.0;
    del *= x / ap;
    sum += del;
    if (std::fabs(del) < std::fabs(sum) * kEps) break;
  }
  return std::exp(ln_front) * sum;
}

double RegularizedGammaQ(double a, double x) {
  if (!(a > 0.0 && x >= 0.0)) return kNaN;
  if (x < a + 1.0) return 1.0 - RegularizedGammaP(a, x);
  if (std::isinf(x)) return 0.0;
  const double ln_front = LogGammaPrefactor(a, x);
  // Numerical Recipes gcf: Legendre's continued fraction, modified Lentz.
  double b = x + 1.0 - a;
  double c = 1.0 / kTiny;
  double dd = 1.0 / b;
  double h = dd;
  for (int i = 1; i < kMaxIterations; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    dd = an * dd + b;
    if (std::fabs(dd) < kTiny) dd = kTiny;
    c = b + an / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    dd = 1.0 / dd;
    const double del = dd * c;
    h *= del;
    if (std::fabs(del - 1.0) <= kEps) break;
  }
  return std::exp(ln_front) * h;
}

double StudentTCdf(double t, double nu) {
  if (std::isnan(t) || !(nu > 0.0)) return kNaN;
  const double tail = StudentTUpperTail(std::fabs(t), nu);
  return t < 0.0 ? tail : 1.0 - tail;
}

double StudentTQuantile(double p, double nu) {
  if (!(nu > 0.0 && p >= 0.0 && p <= 1.0)) return kNaN;
  if (p == 0.0) return -kInf;
  if (p == 1.0) return kInf;
  if (p == 0.5) return 0.0;
  const double tail = p < 0.5 ? p : 1.0 - p;  // exact for p > 0.5
  const double sign = p < 0.5 ? -1.0 : 1.0;
  if (nu > 1e10) return sign * CornishFisherT(tail, nu);
  const double ln_tail = std::log(tail);
  // Newton on g(v) = ln P(T > e^v) - ln tail, g'(v) = -t f(t) / P(T > t); steps capped at 2.
  double v = std::log(std::max(CornishFisherT(tail, nu), 1e-300));
  for (int it = 0; it < 400; ++it) {
    const double ln_upper = LogStudentTUpperTail(v, nu);
    const double g = ln_upper - ln_tail;
    const double slope = -std::exp(LogStudentTDensityTimesT(v, nu) - ln_upper);
    const double step = std::clamp(g / slope, -2.0, 2.0);
    v -= step;
    if (v > 709.782712893384) return sign * kInf;  // beyond DBL_MAX
    if (std::fabs(step) <= 4.0 * kEps * std::max(1.0, std::fabs(v))) break;
  }
  return sign * std::exp(v);
}

double BinomialCdf(long k, long n, double p) {
  if (n < 0 || !(p >= 0.0 && p <= 1.0)) return kNaN;
  if (k < 0) return 0.0;
  if (k >= n) return 1.0;
  return IncompleteBeta(static_cast<double>(n - k), static_cast<double>(k + 1), 1.0 - p, p);
}

double BinomialUpperTail(long k, long n, double p) {
  if (n < 0 || !(p >= 0.0 && p <= 1.0)) return kNaN;
  if (k <= 0) return 1.0;
  if (k > n) return 0.0;
  return IncompleteBeta(static_cast<double>(k), static_cast<double>(n - k + 1), p, 1.0 - p);
}

double ChiSquareSurvival(double x, double dof) {
  if (!(dof > 0.0) || std::isnan(x)) return kNaN;
  if (x <= 0.0) return 1.0;
  return RegularizedGammaQ(0.5 * dof, 0.5 * x);
}

double KolmogorovSurvival(double lambda) {
  if (std::isnan(lambda)) return kNaN;
  if (lambda < 0.042) return 1.0;  // 1 - Q_KS(0.042) < 1e-300
  if (lambda < 1.18) {
    const double y = std::exp(-kPi * kPi / (8.0 * lambda * lambda));
    const double y8 = std::pow(y, 8);
    // y + y^9 + y^25 + y^49 + y^81 (the next term is below 1e-40 relative)
    const double sum =
        y * (1.0 + y8 * (1.0 + y8 * y8 * (1.0 + y8 * y8 * y8 * (1.0 + std::pow(y8, 4)))));
    return 1.0 - std::sqrt(2.0 * kPi) / lambda * sum;
  }
  const double x = std::exp(-2.0 * lambda * lambda);
  const double x3 = x * x * x;
  // 2 (x - x^4 + x^9 - x^16 + x^25)
  return 2.0 * x * (1.0 - x3 * (1.0 - x3 * x * x * (1.0 - x3 * x3 * x * (1.0 - x3 * x3 * x3))));
}

}  // namespace sixdof
