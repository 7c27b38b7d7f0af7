// The weather input of the problem file: the [atmosphere.sounding] table (its keys, its file
// read into the arrays, its resolved copy) and the [wind] table's file.

#include "problem/weather_schema.h"

#include <filesystem>
#include <string>
#include <utility>

#include "problem/referenced_file.h"
#include "sixdof/input/read_context.h"
#include "sixdof/input/schema_builders.h"
#include "sixdof/input/schema_writer.h"
#include "sixdof/input/value_text.h"
#include "sixdof/problem/weather_files.h"

namespace sixdof {
namespace {

using S = SoundingSpec;

constexpr const char* kArrayKeys[] = {"geopotential_height_m", "pressure_pa",
                                      "temperature_k",         "vapour_pressure_pa",
                                      "wind_geopotential_height_m", "wind_speed_mps",
                                      "wind_direction_deg"};

/// The file read into the arrays (checked by its reader), or the inline arrays (checked by
/// the validator, which names their keys).
void FinishSounding(void* object, ReadScope& scope) {
  S& s = As<S>(object);
  bool inline_given = false;
  for (const char* key : kArrayKeys) inline_given = inline_given || scope.Given(key);
  if (s.file.empty()) {
    if (!inline_given) {
      scope.Issue("file", "a sounding: file = \"<path>\" (CSV or University of Wyoming "
                          "TEXT:LIST), or the inline arrays geopotential_height_m, pressure_pa "
                          "and temperature_k");
    }
    return;
  }
  if (inline_given) {
    scope.Issue("file", "either a file or the inline arrays (geopotential_height_m, ...), not both");
    return;
  }
  ReadReferencedFile(scope, "file", s.file, [&](const std::filesystem::path& path) {
    SoundingSpec read = ReadSoundingFile(path, s.file, s.format);
    read.file = s.file;
    read.source = path.string();
    read.blend_depth_m = s.blend_depth_m;
    s = std::move(read);
  });
}

const Schema& SoundingSchema() {
  static const Schema schema = SchemaOf<S>(
      "[atmosphere.sounding] table",
      {Key<&S::file>("file", "",
                     "a sounding file, CSV or University of Wyoming TEXT:LIST, relative to the "
                     "problem file; read into the arrays below")
           .InputOnly()
           .DefaultDoc("none"),
       Key<&S::format>("format", "", "the file's format")
           .Allow({"csv", "wyoming"})
           .InputOnly()
           .DefaultDoc("wyoming when a line starts with the titles PRES HGHT, else csv"),
       Key<&S::blend_depth_m>("blend_depth_m", "m",
                              "geopotential depth of the blend into US 1976 above the top level")
           .Check({Finite(), Greater(0.0), AtMost(100000.0)}),
       Key<&S::geopotential_height_m>("geopotential_height_m", "m",
                                      "level heights, geopotential, strictly increasing")
           .Check({Finite()})
           .DefaultDoc("none"),
       Key<&S::pressure_pa>("pressure_pa", "Pa", "pressure per level, falling with height")
           .Check({Finite()})
           .DefaultDoc("none"),
       Key<&S::temperature_k>("temperature_k", "K", "temperature per level").Check({Finite()}).DefaultDoc("none"),
       Key<&S::vapour_pressure_pa>("vapour_pressure_pa", "Pa",
                                   "water vapour pressure per level; empty: dry air")
           .Check({Finite()})
           .DefaultDoc("none"),
       Key<&S::wind_geopotential_height_m>("wind_geopotential_height_m", "m",
                                           "heights of the winds (wind.model = \"sounding\")")
           .Check({Finite()})
           .DefaultDoc("none"),
       Key<&S::wind_speed_mps>("wind_speed_mps", "m/s", "wind speed per wind height")
           .Check({Finite()})
           .DefaultDoc("none"),
       Key<&S::wind_direction_deg>("wind_direction_deg", "deg",
                                   "direction the wind blows from, clockwise from north")
           .Check({Finite()})
           .DefaultDoc("none")},
      {}, &FinishSounding);
  return schema;
}

void* OpenSounding(void* object, const SchemaTable&, ReadScope&) {
  return &static_cast<ProblemSpec*>(object)->atmosphere.sounding.emplace();
}

const void* ViewSounding(const void* object, const SchemaTable&) {
  const auto& sounding = static_cast<const ProblemSpec*>(object)->atmosphere.sounding;
  return sounding ? &*sounding : nullptr;
}

/// Inline, with the file it was read from as a comment.
std::string WriteSounding(const void* object, const SchemaTable& table, std::string_view prefix) {
  const SoundingSpec* s = static_cast<const SoundingSpec*>(ViewSounding(object, table));
  if (s == nullptr) return "";
  std::string text(1, '\n');
  text += table.Header(prefix) + "\n";
  if (!s->source.empty()) text += FormatCommentLine("Read from " + s->source + " (" + s->format + ")");
  return text + FormatSchemaTables(*table.schema, s, std::string(prefix) + table.path + ".");
}

}  // namespace

SchemaTable SoundingSection() {
  SchemaTable table;
  table.path = "atmosphere.sounding";
  table.kind = TableKind::kSection;
  table.doc = "a measured sounding (atmosphere.model = \"sounding\"): a file or inline levels";
  table.schema = &SoundingSchema();
  table.open = &OpenSounding;
  table.view = &ViewSounding;
  table.write = &WriteSounding;
  return table;
}

void ReadWindFile(ProblemSpec& spec, ReadScope& scope) {
  WindSpec& w = spec.wind;
  if (w.file.empty()) return;
  if (w.model != "table") {
    scope.Issue("wind.file", "wind.model = \"table\" with a wind table file (wind.model is \"" +
                                 w.model + "\")");
    return;
  }
  for (const char* key : {"wind.altitude_m", "wind.speed_mps_table", "wind.from_azimuth_deg_table",
                          "wind.north_mps_table", "wind.east_mps_table"}) {
    if (!scope.Given(key)) continue;
    scope.Issue("wind.file", "either wind.file or the inline table (" + std::string(key) +
                                 " is given), not both");
    return;
  }
  ReadReferencedFile(scope, "wind.file", w.file, [&](const std::filesystem::path& path) {
    const WindSpec read = ReadWindTableFile(path, w.file);
    w.altitude_m = read.altitude_m;
    w.speed_mps_table = read.speed_mps_table;
    w.from_azimuth_deg_table = read.from_azimuth_deg_table;
    w.north_mps_table = read.north_mps_table;
    w.east_mps_table = read.east_mps_table;
  });
}

}  // namespace sixdof
