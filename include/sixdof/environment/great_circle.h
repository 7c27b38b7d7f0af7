#pragma once
// Great-circle geometry on a sphere of radius R: the distance and initial bearing between two
// latitude/longitude points. The ground ranges of the outputs (trajectory.csv's
// ground_range_m) and of the study metrics (range_m, downrange_m, ... of study/metrics.h) are
// this distance with R = the Earth model's semi-major axis (the sphere's radius R_E, or the
// WGS-84 equatorial radius: the convention of the report's eqs 29-30; on WGS-84 it differs
// from the ellipsoidal geodesic by up to ~0.7 % along a meridian, 0 along the equator).

namespace sixdof {

/// Haversine distance (m) on a sphere of radius `radius_m` between latitudes phi1, phi2
/// (rad) whose longitudes differ by `longitude_difference_rad` (lambda2 - lambda1):
///   a = sin^2((phi2 - phi1) / 2) + cos phi1 cos phi2 sin^2(dlambda / 2),
///   d = 2 R atan2(sqrt(a), sqrt(1 - a)).
/// At coincident points (a = 0) the distance is 0 with zero derivative (the distance is not
/// differentiable there; sqrt'(0) would give NaN).
template <typename T>
T GreatCircleDistance(const T& latitude1_rad, const T& latitude2_rad,
                      const T& longitude_difference_rad, double radius_m);

/// Initial bearing (rad, clockwise from north, in (-pi, pi]) of the great circle from point 1
/// to point 2: atan2(sin dlambda cos phi2, cos phi1 sin phi2 - sin phi1 cos phi2 cos dlambda).
template <typename T>
T GreatCircleBearing(const T& latitude1_rad, const T& latitude2_rad,
                     const T& longitude_difference_rad);

}  // namespace sixdof
