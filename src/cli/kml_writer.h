#pragma once
// The KML 2.2 text of `sixdof export kml` (export_command.h) for Google Earth: a run's
// trajectory as a 3-D line with its launch and impact points, or a Monte Carlo study's impact
// points with their 1/2/3-sigma ellipses and mean points on the ground. Text from input files
// (names, sample labels) enters the XML only through XmlEscape; comments hold fixed text only.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace sixdof::cli {

/// Text for XML character data and attribute values: & < > " ' as entities; a control
/// character other than tab, line feed and carriage return (not allowed in XML 1.0, even as
/// a reference) and each byte of an invalid UTF-8 sequence as '?'.
std::string XmlEscape(std::string_view text);

struct GeoPoint {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;  ///< in [-180, 180] for the points made here
  double altitude_m = 0.0;
};

/// The point at `north_m`, `east_m` in the azimuthal equidistant plane of (lat0, lon0) on the
/// sphere of radius `radius_m`: the destination at great-circle distance hypot(north, east)
/// and initial bearing atan2(east, north) from (lat0, lon0). The exact inverse of the metrics
/// impact_north_m / impact_east_m (study/metrics.h: haversine distance on that sphere resolved
/// along the initial bearing). Altitude 0.
GeoPoint NorthEastToGeo(double lat0_deg, double lon0_deg, double north_m, double east_m,
                        double radius_m);

/// At most `max_points` (>= 2) indices of 0..count-1, evenly spread, first and last kept.
std::vector<std::size_t> ThinIndices(std::size_t count, std::size_t max_points);

/// A `sixdof run` folder: the trajectory (already thinned), first point the launch, last the
/// impact.
struct TrajectoryKml {
  std::string name;    ///< the run's name (summary.json "problem", or the folder's name)
  std::string source;  ///< the folder, for the description
  std::size_t rows = 0;  ///< rows of trajectory.csv (the line may hold fewer)
  std::vector<GeoPoint> line;  ///< altitude above the ellipsoid; at least one point
};
std::string FormatTrajectoryKml(const TrajectoryKml& kml);

/// An impact point of one ok sample.
struct ImpactPoint {
  std::string sample;  ///< its label (samples.csv's sample column)
  double north_m = 0.0, east_m = 0.0;
  GeoPoint where;
};

/// A closed 1/2/3-sigma ellipse of ellipses.csv.
struct EllipseLine {
  std::string source;  ///< "montecarlo" or "linear"
  std::string k_sigma;  ///< as written ("1", "2", "3")
  std::vector<GeoPoint> outline;
};

/// A mean point of point.csv.
struct MeanPoint {
  std::string source;
  double north_m = 0.0, east_m = 0.0;
  std::string cep_m;  ///< as written
  GeoPoint where;
};

/// A `sixdof montecarlo` folder.
struct DispersionKml {
  std::string name;    ///< the study's name
  std::string source;  ///< the folder
  GeoPoint launch;
  std::vector<ImpactPoint> impacts;
  std::vector<EllipseLine> ellipses;
  std::vector<MeanPoint> means;
};
std::string FormatDispersionKml(const DispersionKml& kml);

}  // namespace sixdof::cli
