#pragma once
// SIGINT / SIGTERM as a request to stop at the next safe point (issue #15 item 8). The CLI
// installs the handlers; the long loops ask InterruptRequested() where stopping leaves a
// consistent result (an optimizer's iteration, a fit's iteration, a batch's next point) and
// finish with the status "interrupted"; the command then writes what it has (the best point so
// far) and exits with 128 + the signal (130, 143). A second signal ends the process at once.

namespace sixdof {

/// Installs the handlers of SIGINT and SIGTERM.
void InstallInterruptHandlers();

/// Whether a stop was requested.
bool InterruptRequested();

/// The signal that requested it (SIGINT, SIGTERM), or 0.
int InterruptSignal();

/// Requests a stop as the handler does (tests), or clears the request.
void RequestInterrupt(int signal);
void ClearInterrupt();

}  // namespace sixdof
