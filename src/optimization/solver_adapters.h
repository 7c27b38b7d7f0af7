#pragma once
// The solver adapters behind Optimize (optimization/optimize.h). Private to src/optimization
// and the sixdof command's back-end table (cli/backend_table.h), which loads them on first use.

#include <functional>
#include <string>
#include <vector>

#include "sixdof/optimization/optimize.h"

namespace sixdof {

using RecordIteration = std::function<void(const IterationRecord&)>;

/// A row of optimization.csv from an evaluation at x.
IterationRecord MakeRecord(const DesignProblem& problem, const Evaluation& e,
                           const std::vector<double>& x, int start, int iteration);

/// Ipopt from x0 (problem units); calls `record` once per iteration.
StartResult RunIpopt(DesignProblem& problem, const std::vector<double>& x0, int start,
                     const RecordIteration& record);

/// NLopt's `algorithm` from x0; calls `record` once per objective evaluation.
StartResult RunNlopt(DesignProblem& problem, const std::string& algorithm,
                     const std::vector<double>& x0, int start, const RecordIteration& record);

}  // namespace sixdof
