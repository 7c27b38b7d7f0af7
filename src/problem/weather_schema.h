#pragma once
// Private to problem/: the weather input of the problem file (issue #14 item 5), the
// [atmosphere.sounding] table and the [wind] file.

#include "sixdof/input/schema.h"
#include "sixdof/problem/problem_spec.h"

namespace sixdof {

class ReadScope;

/// [atmosphere.sounding]: file and format, or the inline arrays, and blend_depth_m; its
/// finish reads the file into the arrays (issues at the file's lines). Written back inline,
/// only when present.
SchemaTable SoundingSection();

/// The [wind] table read from wind.file (weather_files.h) into the inline arrays, when given;
/// issues go to the scope (the problem file's). Called by the problem schema's finish.
void ReadWindFile(ProblemSpec& spec, ReadScope& scope);

}  // namespace sixdof
