#include "cli/kml_writer.h"

#include <cmath>

#include "sixdof/core/format_number.h"

namespace sixdof::cli {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

/// Length of the valid UTF-8 sequence at text[i] (1..4), 0 when it is not one (overlong
/// forms, surrogates and code points above U+10FFFF are not).
std::size_t Utf8Length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned char low = 0x80, high = 0xBF;  // range of the second byte
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c >= 0xE0 && c <= 0xEF) n = 3, low = c == 0xE0 ? 0xA0 : 0x80, high = c == 0xED ? 0x9F : 0xBF;
  else if (c >= 0xF0 && c <= 0xF4) n = 4, low = c == 0xF0 ? 0x90 : 0x80, high = c == 0xF4 ? 0x8F : 0xBF;
  if (n == 0 || i + n > text.size() || byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return n;
}

/// "lon,lat,alt" of a point, each number in the shortest text that reads back exactly.
std::string Coordinates(const GeoPoint& p) {
  return FormatNumber(p.longitude_deg) + "," + FormatNumber(p.latitude_deg) + "," + FormatNumber(p.altitude_m);
}

/// The opening of a document: declaration, <kml>, <Document> with its name and description.
std::string Begin(const std::string& name, const std::string& description) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n"
         "<Document>\n"
         "  <name>" + XmlEscape(name) + "</name>\n"
         "  <description>" + XmlEscape(description) + "</description>\n";
}

constexpr const char* kEnd = "</Document>\n</kml>\n";

/// A shared style: an icon (color aabbggrr, scale; labels hidden with label_scale 0) or a line.
std::string IconStyle(const char* id, const char* color, double scale, const char* icon, double label_scale) {
  return std::string("  <Style id=\"") + id + "\">\n    <IconStyle>\n      <color>" + color +
         "</color>\n      <scale>" + FormatNumber(scale) +
         "</scale>\n      <Icon><href>http://maps.google.com/mapfiles/kml/shapes/" + icon +
         ".png</href></Icon>\n    </IconStyle>\n    <LabelStyle><scale>" + FormatNumber(label_scale) +
         "</scale></LabelStyle>\n  </Style>\n";
}
std::string LineStyle(const char* id, const char* color, double width) {
  return std::string("  <Style id=\"") + id + "\">\n    <LineStyle>\n      <color>" + color +
         "</color>\n      <width>" + FormatNumber(width) + "</width>\n    </LineStyle>\n  </Style>\n";
}

/// A Placemark with a Point; name and description are plain text (escaped here).
std::string PointPlacemark(const std::string& indent, const std::string& name, const std::string& style,
                           const std::string& description, const GeoPoint& p, const char* altitude_mode) {
  return indent + "<Placemark>\n" + indent + "  <name>" + XmlEscape(name) + "</name>\n" + indent +
         "  <description>" + XmlEscape(description) + "</description>\n" + indent + "  <styleUrl>#" + style +
         "</styleUrl>\n" + indent + "  <Point>\n" + indent + "    <altitudeMode>" + altitude_mode +
         "</altitudeMode>\n" + indent + "    <coordinates>" + Coordinates(p) + "</coordinates>\n" + indent +
         "  </Point>\n" + indent + "</Placemark>\n";
}

/// A Placemark with a LineString, one coordinate tuple a line.
std::string LinePlacemark(const std::string& indent, const std::string& name, const std::string& style,
                          const std::vector<GeoPoint>& points, bool on_ground) {
  std::string text = indent + "<Placemark>\n" + indent + "  <name>" + XmlEscape(name) + "</name>\n" + indent +
                     "  <styleUrl>#" + style + "</styleUrl>\n" + indent + "  <LineString>\n" + indent +
                     "    <tessellate>" + (on_ground ? "1" : "0") + "</tessellate>\n" + indent +
                     "    <altitudeMode>" + (on_ground ? "clampToGround" : "absolute") + "</altitudeMode>\n" +
                     indent + "    <coordinates>\n";
  for (const GeoPoint& p : points) text += indent + "      " + Coordinates(p) + "\n";
  return text + indent + "    </coordinates>\n" + indent + "  </LineString>\n" + indent + "</Placemark>\n";
}

std::string Where(const GeoPoint& p, bool altitude) {
  return "latitude " + FormatNumber(p.latitude_deg) + " deg, longitude " + FormatNumber(p.longitude_deg) +
         " deg" + (altitude ? ", altitude " + FormatNumber(p.altitude_m) + " m above the ellipsoid" : "");
}

}  // namespace

std::string XmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    const std::size_t n = Utf8Length(text, i);
    // U+FFFE and U+FFFF (EF BF BE, EF BF BF: the largest 3-byte forms) are not XML characters.
    if (n == 0 || (n == 3 && text.substr(i, 3) >= "\xEF\xBF\xBE")) {
      out += '?', i += n == 0 ? 1 : n;
      continue;
    }
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') out += '?';
        else out.append(text.substr(i, n));
    }
    i += n;
  }
  return out;
}

GeoPoint NorthEastToGeo(double lat0_deg, double lon0_deg, double north_m, double east_m, double radius_m) {
  const double distance = std::hypot(north_m, east_m);
  const double delta = distance / radius_m;  // central angle
  // Unit bearing (cos, sin) = (north, east) / distance; due north at the launch point itself.
  const double cb = distance > 0 ? north_m / distance : 1.0, sb = distance > 0 ? east_m / distance : 0.0;
  const double p1 = lat0_deg * kDeg, sp = std::sin(p1), cp = std::cos(p1);
  const double sd = std::sin(delta), cd = std::cos(delta);
  // The destination cos(delta) A + sin(delta) (cos(b) N + sin(b) E), A the launch point and N, E
  // its local north and east, in the frame turned by lon0 about the axis; atan2 throughout
  // (no asin/acos: well conditioned near the poles and for short distances).
  const double x = cp * cd - sp * sd * cb, y = sd * sb, z = sp * cd + cp * sd * cb;
  GeoPoint p;
  p.latitude_deg = std::atan2(z, std::hypot(x, y)) / kDeg;
  p.longitude_deg = std::remainder(lon0_deg + std::atan2(y, x) / kDeg, 360.0);
  return p;
}

std::vector<std::size_t> ThinIndices(std::size_t count, std::size_t max_points) {
  std::vector<std::size_t> indices;
  if (count <= max_points || max_points < 2) {
    for (std::size_t i = 0; i < count; ++i) indices.push_back(i);
    return indices;
  }
  // count > max_points: the steps (count-1)/(max_points-1) exceed 1, so the indices increase.
  for (std::size_t i = 0; i < max_points; ++i) {
    const double at = static_cast<double>(i) * static_cast<double>(count - 1) / static_cast<double>(max_points - 1);
    indices.push_back(i + 1 == max_points ? count - 1 : static_cast<std::size_t>(std::llround(at)));
  }
  return indices;
}

std::string FormatTrajectoryKml(const TrajectoryKml& kml) {
  const GeoPoint& launch = kml.line.front();
  const GeoPoint& impact = kml.line.back();
  std::string text = Begin(kml.name, "sixdof run result " + kml.source + ": trajectory.csv, " +
                                         std::to_string(kml.rows) + " rows, drawn with " +
                                         std::to_string(kml.line.size()) + " points (sixdof export kml)");
  text +=
      "  <!-- Heights are altitude_m of trajectory.csv: above the WGS-84 ellipsoid. KML's \"absolute\"\n"
      "       altitude mode means above mean sea level (the EGM96 geoid), so the line is drawn off by\n"
      "       the geoid undulation there (tens of metres, up to about 100 m): good enough for viewing,\n"
      "       not for measuring heights. The impact point may show above or below the terrain. (With\n"
      "       [earth] model = \"sphere\" the heights are above the sphere and the latitudes geocentric:\n"
      "       they are drawn as if they were WGS-84's.) -->\n";
  text += LineStyle("trajectory", "ff00aaff", 3) +
          IconStyle("launch", "ff00ff00", 1.1, "placemark_circle", 1) +
          IconStyle("impact", "ff0000ff", 1.1, "placemark_circle", 1);
  text += LinePlacemark("  ", kml.name, "trajectory", kml.line, /*on_ground=*/false);
  text += PointPlacemark("  ", "launch", "launch", kml.name + ": launch (first point), " + Where(launch, true),
                         launch, "absolute");
  text += PointPlacemark("  ", "impact", "impact", kml.name + ": impact (last point), " + Where(impact, true),
                         impact, "absolute");
  return text + kEnd;
}

std::string FormatDispersionKml(const DispersionKml& kml) {
  std::string text = Begin(kml.name, "sixdof montecarlo result " + kml.source + ": the impact points of " +
                                         std::to_string(kml.impacts.size()) +
                                         " ok samples, the 1/2/3-sigma ellipses and the mean points (sixdof "
                                         "export kml)");
  text +=
      "  <!-- Points of the launch site's north/east plane (impact_north_m, impact_east_m, ellipses.csv,\n"
      "       point.csv) placed by the inverse azimuthal equidistant projection about the launch point on\n"
      "       the sphere of the metrics (great-circle distance hypot(north, east), initial bearing\n"
      "       atan2(east, north)); all clamped to the ground. -->\n";
  text += IconStyle("launch", "ff00ff00", 1.1, "placemark_circle", 1) +
          IconStyle("impact", "ffffaa00", 0.5, "shaded_dot", 0) +
          IconStyle("mean_montecarlo", "ff0000ff", 1.0, "cross-hairs", 1) +
          IconStyle("mean_linear", "ffff5500", 1.0, "cross-hairs", 1) +
          LineStyle("ellipse_montecarlo", "ff0000ff", 2) + LineStyle("ellipse_linear", "ffff5500", 2);
  text += PointPlacemark("  ", "launch", "launch", kml.name + ": launch point, " + Where(kml.launch, false),
                         kml.launch, "clampToGround");
  text += "  <Folder>\n    <name>impact points (" + std::to_string(kml.impacts.size()) + " ok samples)</name>\n";
  for (const ImpactPoint& p : kml.impacts)
    text += PointPlacemark("    ", "sample " + p.sample, "impact",
                           "north " + FormatNumber(p.north_m) + " m, east " + FormatNumber(p.east_m) + " m",
                           p.where, "clampToGround");
  text += "  </Folder>\n  <Folder>\n    <name>1/2/3-sigma ellipses</name>\n";
  for (const EllipseLine& e : kml.ellipses)
    text += LinePlacemark("    ", e.source + " " + e.k_sigma + "-sigma",
                          e.source == "linear" ? "ellipse_linear" : "ellipse_montecarlo", e.outline, true);
  text += "  </Folder>\n  <Folder>\n    <name>mean points</name>\n";
  for (const MeanPoint& m : kml.means)
    text += PointPlacemark("    ", m.source + " mean", m.source == "linear" ? "mean_linear" : "mean_montecarlo",
                           "north " + FormatNumber(m.north_m) + " m, east " + FormatNumber(m.east_m) +
                               " m, CEP " + m.cep_m + " m",
                           m.where, "clampToGround");
  return text + "  </Folder>\n" + kEnd;
}

}  // namespace sixdof::cli
