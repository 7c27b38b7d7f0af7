#include "problem/upper_stage_schema.h"

#include <utility>

#include "problem/problem_registry.h"
#include "problem/table_section_schema.h"
#include "sixdof/input/read_context.h"
#include "sixdof/input/schema_builders.h"
#include "sixdof/problem/problem_spec.h"

namespace sixdof {
namespace {

using S = UpperStageSpec;

void FinishUpperStage(void* item, ReadScope& scope) { As<S>(item).line = scope.line(); }

}  // namespace

const Schema& UpperStageSchema() {
  static const Schema schema = [] {
    std::vector<SchemaKey> keys = {
        Key<&S::separation_time_s>("separation_time_s", "s",
                                   "time of the separation that starts this stage")
            .Check({Finite()}),
        Key<&S::separation_delay_s>("separation_delay_s", "s",
                                    "... or this long after the burnout of the last motor of "
                                    "the stage below (the one dropped)")
            .Check({Finite(), AtLeast(0.0)}),
    };
    for (SchemaKey& key : VehicleKeys<S>()) keys.push_back(std::move(key));
    for (SchemaKey& key : AeroKeys<S>()) keys.push_back(std::move(key));
    return SchemaOf<S>("[[upper_stage]] table", std::move(keys), UpperStageTableSections(),
                       &FinishUpperStage);
  }();
  return schema;
}

}  // namespace sixdof
