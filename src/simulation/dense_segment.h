#pragma once
// Continuous extension of one accepted step, in Hairer's form
//   y(t0 + u h) = r1 + u (r2 + (1 - u)(r3 + u (r4 + (1 - u) r5))),  u in [0, 1].
// DOPRI5 fills all five (4th-order dense output); a cubic Hermite (RK4) has r5 = 0. DOP853's
// 7th-order dense output (`seventh_order`) replaces r5 by
//   r5 + u (r6 + (1 - u)(r7 + u r8))
// (Hairer, Norsett & Wanner, Solving ODEs I, II.6, CONTD8).

// A segment may be completed on first use: DOP853's dense output needs three more stages,
// which a step that no sample, event or termination looks into never evaluates (`pending`).

#include <Eigen/Core>

namespace sixdof {

template <typename T, int N>
struct DenseSegment;

/// What fills a pending segment's coefficients (simulation/dop853_step.h).
template <typename T, int N>
class DenseCompletion {
 public:
  virtual void Complete(DenseSegment<T, N>* segment) const = 0;

 protected:
  ~DenseCompletion() = default;
};

template <typename T, int N>
struct DenseSegment {
  using Vector = Eigen::Matrix<T, N, 1>;
  double t0 = 0.0;
  double h = 0.0;
  Vector r1, r2, r3, r4, r5;
  Vector r6, r7, r8;            ///< seventh_order only
  bool seventh_order = false;
  /// Not null: the coefficients are filled by it on the first evaluation. The completion's
  /// data must outlive that (the stepper's, until its next step).
  const DenseCompletion<T, N>* pending = nullptr;

  /// r1..r4 from the ends: y(t0) = y0, y'(t0) = f0, y(t0 + h) = y1, y'(t0 + h) = f1.
  void SetEnds(double t_start, double step, const Vector& y0, const Vector& f0,
               const Vector& y1, const Vector& f1) {
    t0 = t_start;
    h = step;
    pending = nullptr;
    r1 = y0;
    r2 = y1 - y0;
    r3 = f0 * T(h) - r2;
    r4 = r2 - f1 * T(h) - r3;
  }

  /// Cubic Hermite through (y0, f0) and (y1, f1).
  void SetHermite(double t_start, double step, const Vector& y0, const Vector& f0,
                  const Vector& y1, const Vector& f1) {
    SetEnds(t_start, step, y0, f0, y1, f1);
    r5.setZero();
    seventh_order = false;
  }

  Vector Evaluate(double t) const {
    Ready();
    const T u = T((t - t0) / h);
    const T v = T(1.0) - u;
    if (seventh_order) {
      const Vector c = r5 + (r6 + (r7 + r8 * u) * v) * u;
      return r1 + (r2 + (r3 + (r4 + c * v) * u) * v) * u;
    }
    return r1 + (r2 + (r3 + (r4 + r5 * v) * u) * v) * u;
  }

  /// d y / d t of the interpolant.
  Vector EvaluateDerivative(double t) const {
    Ready();
    const T u = T((t - t0) / h);
    const T v = T(1.0) - u;
    if (seventh_order) return EvaluateDerivative7(u, v);
    const Vector a = r4 + r5 * v;
    const Vector b = r3 + a * u;
    const Vector c = r2 + b * v;
    const Vector db = a - r5 * u;
    const Vector dc = -b + db * v;
    return (c + dc * u) / T(h);
  }

 private:
  /// Completes a pending segment (the segment object itself is never const: it lives in a
  /// stepper's buffers).
  void Ready() const {
    if (pending == nullptr) return;
    const DenseCompletion<T, N>* completion = pending;
    auto* self = const_cast<DenseSegment*>(this);
    self->pending = nullptr;
    completion->Complete(self);
  }

  /// The nested form y = r1 + u F, F = r2 + v E, E = r3 + u D, D = r4 + v C, C = r5 + u B,
  /// B = r6 + v A, A = r7 + u r8 (v = 1 - u), differentiated level by level.
  Vector EvaluateDerivative7(const T& u, const T& v) const {
    const Vector a = r7 + r8 * u;
    const Vector b = r6 + a * v;
    const Vector c = r5 + b * u;
    const Vector d = r4 + c * v;
    const Vector e = r3 + d * u;
    const Vector f = r2 + e * v;
    const Vector db = -a + r8 * v;
    const Vector dc = b + db * u;
    const Vector dd = -c + dc * v;
    const Vector de = d + dd * u;
    const Vector df = -e + de * v;
    return (f + df * u) / T(h);
  }
};

}  // namespace sixdof
