#!/usr/bin/env python3
"""Design arithmetic of problems/sounding_rocket/problem.toml (standard library only).

    python3 problems/sounding_rocket/design.py            # prints every number below
    python3 problems/sounding_rocket/design.py --eng      # also rewrites sr150.eng

Everything here is ASSUMED (an illustrative vehicle, not a real rocket): the geometry, the
component masses, the BATES grain and its burn-rate law, the specific impulse, the fin cant
and the asymmetry. The methods are the textbook ones:
  * Barrowman (1966/67) normal-force slopes and centres of pressure of the nose and the fins
    (subsonic, incompressible: no Mach correction; the constant aero model has none either);
  * strip theory for the fins' roll forcing (cant) and roll damping, with the fins' own
    lift-curve slope per unit area taken from the same Barrowman fin term;
  * the "corrective / damping moment" sum C_mq = -2 sum_i C_Na,i ((x_i - x_cg)/d)^2 per qd/2V;
  * a steady-state BATES burn-back (burn rate r = a P^n, chamber pressure ~ A_b^(1/(1-n)))
    for the shape of the thrust curve, scaled to an assumed web-burn time and Isp.
Stations: x_B forward from the aft end of the body (station 0), the nose tip at 3.20 m.
"""

import math
import sys

G0 = 9.80665

# ---------------------------------------------------------------------------------------------
# Geometry (assumed)
D = 0.150                     # body diameter (m)
R = D / 2
L_BODY = 3.20                 # nose tip to aft end (m)
X_NOSE = L_BODY               # station of the nose tip
L_NOSE = 0.75                 # tangent-ogive nose, 5 calibers
S_REF = math.pi * D * D / 4

# four trapezoidal fins at the aft end
N_FIN = 4
CR, CT, SPAN, SWEEP = 0.30, 0.12, 0.12, 0.18   # root, tip chord, semi-span, LE sweep distance (m)
X_FIN_ROOT_LE = 0.30          # station of the root leading edge (root TE at the aft end)

# ---------------------------------------------------------------------------------------------
# Barrowman normal force


def fin_set(cr, ct, span, sweep, x_f):
    """Barrowman fin term of N_FIN trapezoidal fins whose root leading edge is x_f aft of the
    nose tip: isolated slope, body interference K_fb, slope and centre of pressure from the tip."""
    l_m = math.hypot(sweep + ct / 2 - cr / 2, span)       # mid-chord line length
    cna_f_alone = 4 * N_FIN * (span / D) ** 2 / (1 + math.sqrt(1 + (2 * l_m / (cr + ct)) ** 2))
    k_fb = 1 + R / (span + R)                             # fin-body interference
    xcp_f = (x_f + sweep * (cr + 2 * ct) / (3 * (cr + ct)) +
             (cr + ct - cr * ct / (cr + ct)) / 6)
    return dict(l_m=l_m, cna_f_alone=cna_f_alone, k_fb=k_fb, cna_f=k_fb * cna_f_alone,
                xcp_f=xcp_f)


def barrowman():
    # nose: C_Na = 2 /rad, centre of pressure 0.466 L_n aft of the tip (ogive)
    cna_n = 2.0
    xcp_n = 0.466 * L_NOSE                                # from the tip
    f = fin_set(CR, CT, SPAN, SWEEP, L_BODY - X_FIN_ROOT_LE)
    cna = cna_n + f["cna_f"]
    xcp = (cna_n * xcp_n + f["cna_f"] * f["xcp_f"]) / cna
    return dict(cna_n=cna_n, xcp_n=xcp_n, cna=cna, xcp=xcp, **f)


def fin_strip(b, cr=CR, ct=CT, span=SPAN):
    """Roll forcing per rad of cant and roll damping of the fins by strip theory.

    Each fin's lift-curve slope per unit area a0 = C_Na,fins(isolated, per fin in its own
    plane) S_ref / A_fin; a chord c(r) at radius r in [R, R + span]. b: their fin_set.
    """
    CR, CT, SPAN = cr, ct, span  # noqa: N806 (the formulas below name the fin's geometry)
    a_fin = (CR + CT) / 2 * SPAN
    cna_one = b["cna_f_alone"] / (N_FIN / 2)             # one fin, normal to its own plane
    a0 = cna_one * S_REF / a_fin                          # per rad, per m^2 of fin
    n = 2000
    i1 = i2 = 0.0
    for k in range(n):                                    # midpoint rule
        y = (k + 0.5) / n * SPAN
        c = CR + (CT - CR) * y / SPAN
        r = R + y
        i1 += c * r / n * SPAN
        i2 += c * r * r / n * SPAN
    cl_delta = N_FIN * a0 * i1 / (S_REF * D)              # C_l per rad of cant
    clp = -2 * N_FIN * a0 * i2 / (S_REF * D * D)          # per p d / (2V)
    return dict(a_fin=a_fin, cna_one=cna_one, a0=a0, int_cr=i1, int_cr2=i2,
                cl_delta=cl_delta, clp=clp)


# ---------------------------------------------------------------------------------------------
# Mass properties (assumed components of the vehicle without the motor)
# name, mass (kg), station of its centre (m), own axial and transverse inertia (kg m^2)
def cyl_shell(m, r, length):
    return m * r * r, m * (r * r / 2 + length * length / 12)


def solid_cyl(m, r, length):
    return m * r * r / 2, m * (r * r / 4 + length * length / 12)


COMPONENTS = [
    ("nose cone shell (GFRP)", 2.0, X_NOSE - 2 / 3 * L_NOSE,   # conical shell: I_x = m R^2/2,
     2.0 * R ** 2 / 2, 2.0 * (R ** 2 / 4 + L_NOSE ** 2 / 18)),  # I_t = m (R^2/4 + L^2/18)
    ("payload", 7.0, 2.55) + solid_cyl(7.0, 0.065, 0.40),
    ("recovery and avionics", 4.0, 2.05) + solid_cyl(4.0, 0.065, 0.40),
    ("body tube (CFRP, 2.45 m)", 4.5, 2.45 / 2) + cyl_shell(4.5, 0.074, 2.45),
    ("fins (4 x 0.6 kg)", 2.4, 0.14, 2.4 * ((R + SPAN / 2) ** 2 + SPAN ** 2 / 12),
     2.4 * ((R + SPAN / 2) ** 2 / 2 + CR ** 2 / 12)),
    ("fin can, thrust ring, bulkheads", 2.1, 0.60) + cyl_shell(2.1, 0.07, 0.3),
]

# motor (assumed): case + nozzle, and four BATES grains
CASE_MASS, CASE_STATION = 6.5, 0.57
CASE_R, CASE_LEN = 0.066, 1.10
CASE_IA, CASE_IT = cyl_shell(CASE_MASS, CASE_R, CASE_LEN)
NOZZLE_STATION = 0.0
NOZZLE_EXIT_AREA = 7.8e-3     # exit diameter ~ 100 mm (expansion ratio ~ 6 at a 40.6 mm throat)

C_D = 0.45                    # assumed flight-average drag coefficient
C_M0 = 0.10                   # assumed configurational asymmetry (body-fixed pitching moment)
CANT_DEG = 0.29               # fin cant of problem.toml

GRAINS = dict(count=4, density=1750.0, r_o=0.062, r_i=0.025, h=0.240, sep=0.004)
PROPELLANT_STATION = 0.60
N_BURN = 0.35                 # burn-rate pressure exponent
T_WEB = 4.0                   # web burn time (s)
ISP = 230.0                   # delivered specific impulse at sea level (s)
T_RISE, T_TAIL = 0.05, 0.25   # ignition rise, tail-off after web burnout (s)


def grain_mass(g, x=0.0):
    ri, h = g["r_i"] + x, g["h"] - 2 * x
    return g["count"] * g["density"] * math.pi * (g["r_o"] ** 2 - ri * ri) * h


def burn_area(g, x):
    ri, h = g["r_i"] + x, g["h"] - 2 * x
    return g["count"] * (2 * math.pi * ri * h + 2 * math.pi * (g["r_o"] ** 2 - ri * ri))


def thrust_curve(g):
    """F(t) = v_e rho A_b(x) rdot, rdot = r_ref (A_b/A_b0)^(n/(1-n)); r_ref for T_WEB."""
    web = g["r_o"] - g["r_i"]
    a0 = burn_area(g, 0.0)
    e = N_BURN / (1 - N_BURN)
    # time to burn the web at r_ref = 1: t = integral dx / (A/A0)^e
    m = 4000
    t_unit = sum(web / m / (burn_area(g, (k + 0.5) * web / m) / a0) ** e for k in range(m))
    r_ref = t_unit / T_WEB
    v_e = ISP * G0
    pts = []
    x, t = 0.0, 0.0
    steps = 40
    dx = web / steps
    for k in range(steps + 1):
        x = k * dx
        rdot = r_ref * (burn_area(g, x) / a0) ** e
        f = v_e * g["density"] * burn_area(g, x) * rdot
        pts.append((t, f))
        if k < steps:
            xm = x + dx / 2
            t += dx / (r_ref * (burn_area(g, xm) / a0) ** e)
    return pts, r_ref, v_e


def eng_points(g):
    """The .eng points: 0 N at ignition, the rise, the burn-back, a linear tail-off."""
    burn, r_ref, v_e = thrust_curve(g)
    pts = [(0.0, 0.0)]
    for k, (t, f) in enumerate(burn):
        if k % 4 and k != len(burn) - 1:
            continue
        pts.append((T_RISE + t, f))
    pts.append((T_RISE + burn[-1][0] + T_TAIL, 0.0))
    # scale to the total impulse m_p Isp g0 (the rise and the tail-off add to the web burn's)
    k = grain_mass(g) * v_e / impulse(pts)
    return [(t, f * k) for t, f in pts], r_ref, v_e


def impulse(pts):
    return sum(0.5 * (f0 + f1) * (t1 - t0) for (t0, f0), (t1, f1) in zip(pts, pts[1:]))


def mass_properties(mp, x_depth):
    """Vehicle + case + propellant of mass mp (BATES geometry at depth x_depth)."""
    g = GRAINS
    items = [(m, x, ia, it) for _, m, x, ia, it in COMPONENTS]
    items.append((CASE_MASS, CASE_STATION, CASE_IA, CASE_IT))
    if mp > 0:
        ri, h = g["r_i"] + x_depth, g["h"] - 2 * x_depth
        pitch = g["h"] + g["sep"]
        d2 = sum(((k - (g["count"] - 1) / 2) * pitch) ** 2 for k in range(g["count"])) / g["count"]
        items.append((mp, PROPELLANT_STATION, mp * (g["r_o"] ** 2 + ri * ri) / 2,
                      mp * ((g["r_o"] ** 2 + ri * ri) / 4 + h * h / 12 + d2)))
    return combine(items)


def combine(items):
    """Mass, CG station, I_x and I_t about the CG of (mass, station, own I_x, own I_t) items."""
    m = sum(i[0] for i in items)
    cg = sum(i[0] * i[1] for i in items) / m
    ix = sum(i[2] for i in items)
    it = sum(i[3] + i[0] * (i[1] - cg) ** 2 for i in items)
    return m, cg, ix, it


def dry_vehicle():
    return combine([(m, x, ia, it) for _, m, x, ia, it in COMPONENTS])


def main():
    b = barrowman()
    s = fin_strip(b)
    print("== Barrowman (subsonic), d = %.3f m, S = %.6f m^2" % (D, S_REF))
    print("nose: C_Na %.3f /rad at %.4f m from the tip" % (b["cna_n"], b["xcp_n"]))
    print("fins: l_m %.4f m, isolated C_Na %.4f, K_fb %.4f, C_Na %.4f /rad at %.4f m from the tip"
          % (b["l_m"], b["cna_f_alone"], b["k_fb"], b["cna_f"], b["xcp_f"]))
    print("total: C_Na %.4f /rad, x_cp %.4f m from the tip (station %.4f)"
          % (b["cna"], b["xcp"], X_NOSE - b["xcp"]))
    cma_nose = -b["cna"] * b["xcp"] / D
    print("C_m_alpha about the nose tip: -C_Na x_cp / d = %.3f /rad" % cma_nose)
    print("constant model input: normal_force_slope_per_rad = C_Na - C_D = %.4f - %.2f = %.4f"
          " (the model's body normal force is (C_N_alpha + C_D) sin alpha)" % (b["cna"], C_D, b["cna"] - C_D))
    print("== fin strip theory")
    print("fin area %.5f m^2, one fin C_Na %.4f (S_ref), a0 %.4f /rad per unit fin area"
          % (s["a_fin"], s["cna_one"], s["a0"]))
    print("int c r dr %.6e m^3, int c r^2 dr %.6e m^4" % (s["int_cr"], s["int_cr2"]))
    print("C_l_delta %.4f /rad of cant, C_lp %.4f per pd/2V" % (s["cl_delta"], s["clp"]))
    print("steady spin per unit cant: p_ss / V = -2 C_l_delta delta / (C_lp d) = %.4f rad/m per deg"
          % (-2 * s["cl_delta"] * math.radians(1) / (s["clp"] * D)))

    print("== mass properties")
    m, cg, ix, it = dry_vehicle()
    for c in COMPONENTS:
        print("  %-34s %5.2f kg at %.3f m" % c[:3])
    print("vehicle without motor: %.3f kg, CG station %.4f (%.4f m from the tip), I_x %.4f, I_t %.4f"
          % (m, cg, X_NOSE - cg, ix, it))
    g = GRAINS
    mp0 = grain_mass(g)
    print("case %.2f kg at %.3f, I_a %.5f I_t %.5f" % (CASE_MASS, CASE_STATION, CASE_IA, CASE_IT))
    print("grains: %d x (r_o %.3f r_i %.3f h %.3f), %.1f kg/m^3: %.4f kg; stack %.3f m"
          % (g["count"], g["r_o"], g["r_i"], g["h"], g["density"], mp0,
             g["count"] * g["h"] + (g["count"] - 1) * g["sep"]))
    web = g["r_o"] - g["r_i"]
    for label, mp, x in (("ignition", mp0, 0.0), ("burnout", 0.0, web)):
        mm, c, a, t = mass_properties(mp, x)
        sm = (b["xcp"] - (X_NOSE - c)) / D
        cma_cg = -b["cna"] * sm
        print("%-8s: m %.3f kg, CG station %.4f (%.4f from tip), I_x %.4f, I_t %.4f, "
              "static margin %.3f cal, C_m_alpha(cg) %.3f"
              % (label, mm, c, X_NOSE - c, a, t, sm, cma_cg))
        # C_mq at this CG
        lf = (b["xcp_f"] - (X_NOSE - c)) / D
        ln = (b["xcp_n"] - (X_NOSE - c)) / D
        cmq = -2 * (b["cna_f"] * lf * lf + b["cna_n"] * ln * ln)
        print("          C_mq = -2 (C_Na,f l_f^2 + C_Na,n l_n^2) = -2 (%.3f %.3f^2 + %.1f %.3f^2) = %.1f"
              % (b["cna_f"], lf, b["cna_n"], ln, cmq))

    # the asymmetry: C_m0 as the moment of one fin pair at incidence eps about the ignition CG
    m0, c0, _, _ = mass_properties(mp0, 0.0)
    arm = (b["xcp_f"] - (X_NOSE - c0)) / D
    print("== asymmetry: C_m0 = %.3f = C_Na,fins (l_f/d) eps = %.3f x %.3f eps -> eps = %.3f deg;"
          " non-rolling trim -C_m0/C_m_alpha(cg) = %.4f deg (ignition) ... %.4f deg (burnout)"
          % (C_M0, b["cna_f"], arm, math.degrees(C_M0 / (b["cna_f"] * arm)),
             math.degrees(C_M0 / (b["cna"] * (b["xcp"] - (X_NOSE - c0)) / D)),
             math.degrees(C_M0 / (b["cna"] * (b["xcp"] - (X_NOSE - mass_properties(0.0, web)[1])) / D))))
    print("== fin cant: C_l0 = C_l_delta delta = %.4f x %.2f deg = %.6f"
          % (s["cl_delta"], CANT_DEG, s["cl_delta"] * math.radians(CANT_DEG)))
    print("== thrust curve")
    pts, r_ref, v_e = eng_points(g)
    imp = impulse(pts)
    print("burn rate at ignition %.4f mm/s, v_e %.1f m/s; curve impulse %.0f N s, "
          "I/m_p = %.1f m/s (Isp %.1f s), burn %.3f s, mean thrust %.0f N, peak %.0f N"
          % (r_ref * 1e3, v_e, imp, imp / mp0, imp / mp0 / G0, pts[-1][0], imp / pts[-1][0],
             max(f for _, f in pts)))
    if "--eng" in sys.argv:
        path = __file__.rsplit("/", 1)[0] + "/sr150.eng"
        with open(path, "w") as out:
            out.write("; ASSUMED thrust curve of the sounding_rocket example (not a real motor):\n")
            out.write("; 4 BATES grains r_o 62 mm, r_i 25 mm, h 240 mm, 1750 kg/m^3 (%.2f kg),\n" % mp0)
            out.write("; burn-back with r = a P^n, n = %.2f, web burn %.1f s, Isp %.0f s, %.2f s rise,\n"
                      % (N_BURN, T_WEB, ISP, T_RISE))
            out.write("; %.2f s linear tail-off; thrust scaled to the impulse m_p Isp g0. design.py --eng.\n" % T_TAIL)
            out.write("SR150 132 1100 0 %.3f %.3f Assumed\n" % (mp0, mp0 + CASE_MASS))
            for t, f in pts:
                out.write("%.4f %.1f\n" % (t, f))
        print("wrote", path)


if __name__ == "__main__":
    main()
