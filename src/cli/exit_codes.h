#pragma once
// Exit codes of the sixdof command (README "Errors").

#include "sixdof/core/interrupt.h"

namespace sixdof::cli {

/// After SIGINT / SIGTERM: 128 + the signal (130, 143), the shell's convention.
inline int ExitInterrupted() { return 128 + InterruptSignal(); }

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;          ///< I/O and unexpected errors
inline constexpr int kExitInputError = 2;       ///< bad problem file, table, deck or flag
inline constexpr int kExitNumericalFailure = 3; ///< simulation/solver status other than success


}  // namespace sixdof::cli
