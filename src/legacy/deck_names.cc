// The names of the deck's Y and KY entries (Table 9 and "Options and Controls"), for messages.

#include "legacy/deck_to_spec.h"

#include "sixdof/vehicle/nol_aero.h"

namespace sixdof::deck {

const char* CoefficientSymbol(int coefficient) {
  static const char* const kSymbols[kNumNolCoefficients] = {
      "C_x", "C_xp", "C_y", "C_z", "C_l", "C_ldelta", "C_lp", "C_m", "C_n", "C_mq", "C_np",
      "C_mdeltaA"};
  return kSymbols[coefficient];
}

std::string YName(int i) {
  switch (i) {
    case 200: return "h_t (ft)";
    case 201: return "t_t (s)";
    case 202: return "alpha_bar_t (deg)";
    case 203: return "A_H (ft)";
    case 204: return "omega_E (rad/s)";
    case 205: return "ERROR";
    case 206: return "ENE";
    case 207: return "Delta t_0 (s)";
    case 208: return "t_0 (s)";
    case 215: return "h (ft)";
    case 216: return "V_E (ft/s)";
    case 217: return "A_E (deg)";
    case 218: return "gamma_E (deg)";
    case 219: return "theta (deg)";
    case 220: return "tau_E (deg)";
    case 221: return "psi_E (deg)";
    case 222: return "alpha_bar (deg)";
    case 223: return "phi (deg)";
    case 224: return "p (rad/s)";
    case 225: return "q (rad/s)";
    case 226: return "r (rad/s)";
    case 227: return "V_W (ft/s)";
    case 228: return "A_W (deg)";
    case 229: return "R_E (ft)";
    case 230: return "I_x (slug ft^2)";
    case 231: return "I_y (slug ft^2)";
    case 232: return "I_z (slug ft^2)";
    case 233: return "m (slug)";
    case 234: return "A (ft^2)";
    case 235: return "d (ft)";
    case 236: return "delta (rad)";
    case 237: return "delta_A (rad)";
    case 238: return "delta_B (rad)";
    default: return "available for input";
  }
}

std::string KyName(int i) {
  static const char* const kNames[] = {
      "", "date", "run no.", "J", "N", "L", "M", "wind", "[l_B] correction", "print frequency",
      "[l_B][l_B]^T print frequency", "aero option", "k"};
  if (i >= 1 && i <= 12) return kNames[i];
  if (i >= 21 && i < 21 + kNumNolCoefficients) {
    return std::string(CoefficientSymbol(i - 21)) + " table";
  }
  if (i == 33) return "D table";
  if (i == 34) return "V_W table";
  if (i == 35) return "A_W table";
  return "available for input";
}

}  // namespace sixdof::deck
