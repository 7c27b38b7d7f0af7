#include "sixdof/montecarlo/normal.h"

#include <cmath>
#include <limits>

namespace sixdof {
namespace {

constexpr double kInvSqrt2Pi = 0.398942280401432677939946059934;  // 1 / sqrt(2 pi)

// exp(-y^2/2) evaluated as exp(-yh^2/2) * exp(-(y-yh)(y+yh)/2), yh = trunc(16 y)/16 exact,
// so that the rounding of y*y does not spoil the relative accuracy in the far tail.
double SplitGaussianExp(double y) {
  const double yh = std::trunc(y * 16.0) / 16.0;
  const double del = (y - yh) * (y + yh);
  return std::exp(-0.5 * yh * yh) * std::exp(-0.5 * del);
}

}  // namespace

double NormalPdf(double z) { return kInvSqrt2Pi * std::exp(-0.5 * z * z); }

double NormalCdf(double z) {
  if (std::isnan(z)) return z;
  if (std::isinf(z)) return z < 0.0 ? 0.0 : 1.0;
  // Cody's coefficients (ANORM, TOMS 715).
  static constexpr double a[5] = {2.2352520354606839287, 161.02823106855587881,
                                  1067.6894854603709582, 18154.981253343561249,
                                  0.065682337918207449113};
  static constexpr double b[4] = {47.20258190468824187, 976.09855173777669322,
                                  10260.932208618978205, 45507.789335026729956};
  static constexpr double c[9] = {
      0.39894151208813466764, 8.8831497943883759412, 93.506656132177855979,
      597.27027639480026226,  2494.5375852903726711, 6848.1904505362823326,
      11602.651437647350124,  9842.7148383839780218, 1.0765576773720192317e-8};
  static constexpr double d[8] = {
      22.266688044328115691, 235.38790178262499861, 1519.377599407554805,  6485.558298266760755,
      18615.571640885098091, 34900.952721145977266, 38912.003286093271411, 19685.429676859990727};
  static constexpr double p[6] = {0.21589853405795699,   0.1274011611602473639,
                                  0.022235277870649807,  0.001421619193227893466,
                                  2.9112874951168792e-5, 0.02307344176494017303};
  static constexpr double q[5] = {1.28426009614491121, 0.468238212480865118, 0.0659881378689285515,
                                  0.00378239633202758244, 7.29751555083966205e-5};
  const double y = std::fabs(z);
  if (y <= 0.67448975) {
    const double zsq = y > 1.11e-16 ? z * z : 0.0;
    double num = a[4] * zsq;
    double den = zsq;
    for (int i = 0; i < 3; ++i) {
      num = (num + a[i]) * zsq;
      den = (den + b[i]) * zsq;
    }
    return 0.5 + z * (num + a[3]) / (den + b[3]);
  }
  double tail;                      // P(Z > y)
  if (y <= 5.656854249492380195) {  // sqrt(32)
    double num = c[8] * y;
    double den = y;
    for (int i = 0; i < 7; ++i) {
      num = (num + c[i]) * y;
      den = (den + d[i]) * y;
    }
    tail = SplitGaussianExp(y) * (num + c[7]) / (den + d[7]);
  } else {
    const double ysq = 1.0 / (z * z);
    double num = p[5] * ysq;
    double den = ysq;
    for (int i = 0; i < 4; ++i) {
      num = (num + p[i]) * ysq;
      den = (den + q[i]) * ysq;
    }
    const double r = ysq * (num + p[4]) / (den + q[4]);
    tail = SplitGaussianExp(y) * (kInvSqrt2Pi - r) / y;
  }
  return z < 0.0 ? tail : 1.0 - tail;
}

double NormalQuantile(double p) {
  if (std::isnan(p) || p < 0.0 || p > 1.0) return std::numeric_limits<double>::quiet_NaN();
  if (p == 0.0) return -std::numeric_limits<double>::infinity();
  if (p == 1.0) return std::numeric_limits<double>::infinity();
  // Wichura AS 241 (PPND16) coefficients.
  static constexpr double a[8] = {3.3871328727963666080e0,  1.3314166789178437745e+2,
                                  1.9715909503065514427e+3, 1.3731693765509461125e+4,
                                  4.5921953931549871457e+4, 6.7265770927008700853e+4,
                                  3.3430575583588128105e+4, 2.5090809287301226727e+3};
  static constexpr double b[8] = {1.0,
                                  4.2313330701600911252e+1,
                                  6.8718700749205790830e+2,
                                  5.3941960214247511077e+3,
                                  2.1213794301586595867e+4,
                                  3.9307895800092710610e+4,
                                  2.8729085735721942674e+4,
                                  5.2264952788528545610e+3};
  static constexpr double c[8] = {1.42343711074968357734e0,  4.63033784615654529590e0,
                                  5.76949722146069140550e0,  3.64784832476320460504e0,
                                  1.27045825245236838258e0,  2.41780725177450611770e-1,
                                  2.27238449892691845833e-2, 7.74545014278341407640e-4};
  static constexpr double d[8] = {1.0,
                                  2.05319162663775882187e0,
                                  1.67638483018380384940e0,
                                  6.89767334985100004550e-1,
                                  1.48103976427480074590e-1,
                                  1.51986665636164571966e-2,
                                  5.47593808499534494600e-4,
                                  1.05075007164441684324e-9};
  static constexpr double e[8] = {6.65790464350110377720e0,  5.46378491116411436990e0,
                                  1.78482653991729133580e0,  2.96560571828504891230e-1,
                                  2.65321895265761230930e-2, 1.24266094738807843860e-3,
                                  2.71155556874348757815e-5, 2.01033439929228813265e-7};
  static constexpr double f[8] = {1.0,
                                  5.99832206555887937690e-1,
                                  1.36929880922735805310e-1,
                                  1.48753612908506148525e-2,
                                  7.86869131145613259100e-4,
                                  1.84631831751005468180e-5,
                                  1.42151175831644588870e-7,
                                  2.04426310338993978564e-15};
  auto horner = [](const double(&k)[8], double x) {
    double v = k[7];
    for (int i = 6; i >= 0; --i) v = v * x + k[i];
    return v;
  };
  const double q = p - 0.5;
  if (std::fabs(q) <= 0.425) {
    const double r = 0.180625 - q * q;
    return q * horner(a, r) / horner(b, r);
  }
  double r = q < 0.0 ? p : 1.0 - p;  // 1 - p is exact for p >= 0.5
  r = std::sqrt(-std::log(r));
  double value;
  if (r <= 5.0) {
    r -= 1.6;
    value = horner(c, r) / horner(d, r);
  } else {
    r -= 5.0;
    value = horner(e, r) / horner(f, r);
  }
  return q < 0.0 ? -value : value;
}

}  // namespace sixdof
