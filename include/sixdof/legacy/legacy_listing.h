#pragma once
// listing.txt of a legacy-deck run: the printout of the 1964 program (MAIN's input echo, then
// OUT's pages, Table 6 and Table 12), in English units.
//
//   - the input echo: KY(21)-KY(JO) (ITAB = 0), KY(1), KY(2), KY(3)-KY(20 or JO) in 10I10,
//     Y(200)-Y(INT) in 1P5E17.6, each record double-spaced, then a new page;
//   - a line every KY(9) integration steps, plus the first and the last (OUT stores them);
//     pages of 45 lines, each page printed in the five formats of Table 12, each format headed
//     "RUN KY(2) ... FORMAT n" / "KY(1) ... PAGE n", its column names (the listing's FORMAT
//     10-14 texts, with FORMAT 13's duplicated FX read as the FX FY FZ of Table 12) and units
//     (Table 12), on a page of its own:
//       1  t, h, V_E, V_A, M, Qbar, gamma_E                 1PE13.4, 1P6E17.7
//       2  t, alpha_bar, phi, phi', alpha, beta, q, r       1PE13.4, 1P7E15.5
//       3  t, Delta t, p, R_tau, R_psi, phi-dot (eq 34)     1PE13.4, 1P5E21.7
//       4  t, F_x, F_y, F_z, M_x, M_y, M_z                  1PE13.4, 1P6E17.7
//       5  t, X_R'', Y_R'', Z_R'', X_R', Y_R', Z_R'         1PE13.4, 1P6E17.7
//     (X_R, Y_R, Z_R are the report's inertial axes, X_R polar: our z, x, y);
//   - with KY(8) = 1 and KY(10) > 0, TERM's [l_B][l_B]^T (1X, 1P9E13.5, column-major, in the
//     report's inertial axes) every KY(10) steps, between the pages as TERM prints it. (The
//     listing's COUNT test prints every KY(10) + 1 corrections; the report's text says every
//     KY(10) steps, which is followed here. The iterations at termination print none.)
// Carriage control is rendered as text: a double-spaced record gets a blank line before it, a
// new page a form feed.

#include <string>

#include "sixdof/dynamics/vehicle_model.h"
#include "sixdof/legacy/legacy_deck.h"
#include "sixdof/simulation/simulation_result.h"

namespace sixdof {

/// The steps between the samples a deck run is simulated with: gcd(KY(9), KY(10)) when the
/// [l_B][l_B]^T print is requested, else KY(9).
int DeckSampleStride(const DeckRun& run);

/// Of a result sampled every `stride` steps (output.every_steps = stride), the samples the
/// listing prints: the first, every KY(9)-th step, the last.
SimulationResult<double> DeckPrintedSamples(const DeckRun& run,
                                            const SimulationResult<double>& result, int stride);

/// The listing of one run from its result sampled every DeckSampleStride(run) steps.
std::string FormatDeckListing(const LegacyDeck& deck, const DeckRun& run,
                              const Model<double>& model, const SimulationResult<double>& result);

}  // namespace sixdof
