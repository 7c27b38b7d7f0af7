#pragma once
// Private to problem/: the [[upper_stage]] table of the problem file (problem_spec.h
// UpperStageSpec): when it separates, and its [vehicle] and [aero] with the problem's own keys
// and coefficient tables, under [upper_stage.vehicle], [upper_stage.aero], [upper_stage.aero.cx].

#include "sixdof/input/schema.h"

namespace sixdof {

/// The keys and tables of one [[upper_stage]] (validation, validate_stages.cc, requires
/// exactly one of separation_time_s and separation_delay_s, also after --set).
const Schema& UpperStageSchema();

}  // namespace sixdof
