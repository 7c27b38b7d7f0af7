#pragma once
// TERM's correction of the direction-cosine matrix (report option f): [l_B] <- ([l_B] +
// [l_B]^-T) / 2, `iterations` times, in the state.

#include "sixdof/dynamics/state.h"
#include "sixdof/math/rotation.h"

namespace sixdof {

template <typename T>
void CorrectAttitude(int iterations, StateVector<T>* y) {
  SetAttitudeR_IB<T>(OrthogonalizeDcm(AttitudeR_IB(*y), iterations), y);
}

}  // namespace sixdof
