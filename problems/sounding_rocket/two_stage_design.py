#!/usr/bin/env python3
"""Design arithmetic of problems/sounding_rocket/two_stage.toml (standard library only).

    python3 problems/sounding_rocket/two_stage_design.py

The upper stage is the single-stage rocket of design.py (problem.toml), unchanged, on top of an
ASSUMED booster of the same 0.15 m diameter: a 2.0 m body with four larger, uncanted fins and a
four-grain BATES motor. Stations: x_B forward from the booster's aft end (0); the upper stage's
stations are design.py's plus 2.0 m (its nose tip at 5.20 m). Same methods as design.py
(Barrowman, fin strip theory, the C_mq sum); the booster's thrust curve is a trapezoid scaled
to the impulse m_p Isp g0.
"""

import math

import design as d

SHIFT = 2.0                   # the upper stage's aft end sits at station 2.0
X_NOSE = d.L_BODY + SHIFT     # 5.20
L_STACK = X_NOSE

# booster fins (uncanted): root, tip chord, semi-span, LE sweep distance (m); root TE at 0
BCR, BCT, BSPAN, BSWEEP = 0.40, 0.15, 0.16, 0.25
B_FIN_ROOT_LE = 0.40

BOOSTER = [  # name, mass (kg), station (m), own I_x, I_t (kg m^2)
    ("booster body tube (CFRP, 2.0 m)", 3.5, 1.0) + d.cyl_shell(3.5, 0.074, 2.0),
    ("booster fins (4 x 1.0 kg)", 4.0, 0.20, 4.0 * ((d.R + BSPAN / 2) ** 2 + BSPAN ** 2 / 12),
     4.0 * ((d.R + BSPAN / 2) ** 2 / 2 + BCR ** 2 / 12)),
    ("fin can, thrust ring, bulkheads", 2.5, 0.60) + d.cyl_shell(2.5, 0.07, 0.3),
    ("interstage coupler and separation ring", 1.5, 2.0) + d.cyl_shell(1.5, 0.074, 0.2),
]
B_GRAINS = dict(count=4, density=1750.0, r_o=0.062, r_i=0.025, h=0.300, sep=0.004)
B_PROPELLANT_STATION = 0.75
B_CASE_MASS, B_CASE_STATION = 7.5, 0.72
B_CASE_IA, B_CASE_IT = d.cyl_shell(B_CASE_MASS, 0.066, 1.35)
B_ISP = 225.0                 # s
B_TIMES = (0.0, 0.05, 2.60, 2.90)
B_SHAPE = (0.0, 1.0, 0.92, 0.0)  # thrust relative to the peak at those times
C_D_STACK = 0.50              # assumed flight average with the booster's fins


def main():
    # upper stage: design.py's dry vehicle shifted
    m2, cg2, ix2, it2 = d.dry_vehicle()
    print("== upper stage (problem.toml's rocket, stations + %.1f m)" % SHIFT)
    print("structure: %.3f kg, CG station %.4f, I_x %.4f, I_t %.4f" % (m2, cg2 + SHIFT, ix2, it2))
    # the stack's structure: both stages without any motor
    items = [(c[1], c[2] + SHIFT, c[3], c[4]) for c in d.COMPONENTS]
    items += [(c[1], c[2], c[3], c[4]) for c in BOOSTER]
    m1, cg1, ix1, it1 = d.combine(items)
    for c in BOOSTER:
        print("  %-40s %5.2f kg at %.3f m" % c[:3])
    print("== stack structure (both stages, no motors): %.3f kg, CG station %.4f, I_x %.4f, "
          "I_t %.4f" % (m1, cg1, ix1, it1))
    mp = d.grain_mass(B_GRAINS)
    g = B_GRAINS
    print("booster grains: %d x (r_o %.3f r_i %.3f h %.3f): %.4f kg, stack %.3f m; case %.2f kg "
          "I_a %.5f I_t %.5f" % (g["count"], g["r_o"], g["r_i"], g["h"], mp,
                                  g["count"] * g["h"] + (g["count"] - 1) * g["sep"], B_CASE_MASS,
                                  B_CASE_IA, B_CASE_IT))
    shape_impulse = sum(0.5 * (f0 + f1) * (t1 - t0) for t0, t1, f0, f1 in
                        zip(B_TIMES, B_TIMES[1:], B_SHAPE, B_SHAPE[1:]))
    peak = mp * B_ISP * d.G0 / shape_impulse
    print("booster curve: time_s = %s, thrust_n = [%s] (impulse %.0f N s, Isp %.0f s)"
          % (list(B_TIMES), ", ".join("%.1f" % (peak * f) for f in B_SHAPE),
             peak * shape_impulse, B_ISP))
    lift_off = m1 + mp + B_CASE_MASS + d.grain_mass(d.GRAINS) + d.CASE_MASS
    print("lift-off mass %.3f kg, thrust/weight %.1f" % (lift_off, peak / (lift_off * d.G0)))

    # stack aerodynamics: nose, the upper stage's fins, the booster's fins
    b_up = d.fin_set(d.CR, d.CT, d.SPAN, d.SWEEP, X_NOSE - (d.X_FIN_ROOT_LE + SHIFT))
    b_lo = d.fin_set(BCR, BCT, BSPAN, BSWEEP, X_NOSE - B_FIN_ROOT_LE)
    cna_n, xcp_n = 2.0, 0.466 * d.L_NOSE
    cna = cna_n + b_up["cna_f"] + b_lo["cna_f"]
    xcp = (cna_n * xcp_n + b_up["cna_f"] * b_up["xcp_f"] + b_lo["cna_f"] * b_lo["xcp_f"]) / cna
    print("== stack Barrowman: upper fins C_Na %.4f at %.4f, booster fins C_Na %.4f at %.4f m "
          "from the tip; total C_Na %.4f at %.4f (station %.4f)"
          % (b_up["cna_f"], b_up["xcp_f"], b_lo["cna_f"], b_lo["xcp_f"], cna, xcp, X_NOSE - xcp))
    print("normal_force_slope_per_rad = C_Na - C_D = %.4f; C_m_alpha about the nose tip %.3f"
          % (cna - C_D_STACK, -cna * xcp / d.D))
    s_up = d.fin_strip(b_up)
    s_lo = d.fin_strip(b_lo, BCR, BCT, BSPAN)
    print("roll: C_l0 (upper fins' cant) %.6f; C_lp upper %.4f + booster %.4f = %.4f"
          % (s_up["cl_delta"] * math.radians(d.CANT_DEG), s_up["clp"], s_lo["clp"],
             s_up["clp"] + s_lo["clp"]))
    cmq = []
    for label, m_p in (("lift-off", mp), ("booster burnout", 0.0)):
        it_items = items + [(B_CASE_MASS, B_CASE_STATION, 0, 0), (d.CASE_MASS, d.CASE_STATION + SHIFT, 0, 0),
                            (d.grain_mass(d.GRAINS), d.PROPELLANT_STATION + SHIFT, 0, 0)]
        if m_p > 0:
            it_items.append((m_p, B_PROPELLANT_STATION, 0, 0))
        cg = d.combine(it_items)[1]
        arms = [(cna_n, xcp_n), (b_up["cna_f"], b_up["xcp_f"]), (b_lo["cna_f"], b_lo["xcp_f"])]
        value = -2 * sum(c * ((x - (X_NOSE - cg)) / d.D) ** 2 for c, x in arms)
        cmq.append(value)
        print("%-15s: CG station %.4f, static margin %.3f cal, C_mq %.1f"
              % (label, cg, (xcp - (X_NOSE - cg)) / d.D, value))
    print("pitch_damping_per_rad (mean) %.1f" % (sum(cmq) / 2))


if __name__ == "__main__":
    main()
