#!/usr/bin/env python3
"""Writes problems/weather/synthetic_sounding.txt (standard library only).

    python3 problems/weather/make_sounding.py > problems/weather/synthetic_sounding.txt

A SYNTHETIC radiosonde sounding in the University of Wyoming TEXT:LIST format (the page the
archive at weather.uwyo.edu/upperair returns, saved as HTML): an invented coastal station
"99999 SYN" at 10 m, a cool, moist marine layer under a sharp inversion at 450-650 m, a
mid-latitude troposphere with a westerly jet of about 80 kt near 10.5 km, the tropopause near
11.9 km and easterlies in the summer stratosphere, up to 10 hPa (about 31 km). It is not a
real observation: every number comes from the profiles below.

Construction: temperature, relative humidity and wind (direction from, speed) are piecewise
linear in geopotential height between the knots below; the pressure is integrated
hydrostatically upward from the surface pressure with the virtual temperature (10 m steps,
trapezoidal in 1/T_v); the mandatory levels are found by inverting p(H). Dew point from the
vapour pressure with Bolton's (1980) formula inverted; MIXR = 622 e/(p - e); THTA = T
(1000/p)^0.2854; THTV = THTA (1 + 0.61 r); THTE Bolton (1980) eq. 43. Like the archive: the
1000 hPa level below the ground is listed with its extrapolated height only; humidity is
missing above 100 hPa; some significant temperature levels have no wind.
"""

import math

G0 = 9.80665
RD = 8314.32 / 28.9644
EPS = 18.01528 / 28.9644

SURFACE_H = 10.0
SURFACE_P = 996.4  # hPa

# (geopotential height m', temperature C)
T_KNOTS = [(-100, 16.7), (10, 15.8), (450, 11.9), (650, 19.6), (1500, 15.4), (3000, 5.9),
           (5500, -10.8), (8000, -29.6), (10500, -48.7), (11900, -56.9), (13500, -58.3),
           (16000, -62.1), (17500, -61.0), (20000, -57.5), (25000, -50.6), (32000, -41.5)]
# (geopotential height m', relative humidity %)
RH_KNOTS = [(-100, 86), (10, 87), (440, 96), (660, 28), (1500, 22), (3000, 35), (5500, 18),
            (8000, 25), (10500, 30), (11900, 15), (16000, 5), (32000, 5)]
# (geopotential height m', direction from deg, speed kt)
WIND_KNOTS = [(-100, 320, 8), (10, 320, 8), (450, 315, 12), (1500, 290, 15), (3000, 270, 22),
              (5500, 265, 38), (8000, 260, 62), (10500, 255, 81), (11900, 255, 74),
              (13500, 260, 46), (16000, 270, 22), (17500, 300, 8), (20000, 80, 10),
              (25000, 90, 18), (32000, 95, 27)]

MANDATORY = [1000, 925, 850, 700, 500, 400, 300, 250, 200, 150, 100, 70, 50, 30, 20, 10]
# Significant levels by height (m'); those in NO_WIND are listed without a wind.
SIGNIFICANT = [450, 650, 1500, 3000, 5500, 8000, 10500, 11900, 12600, 13500, 16000, 17500,
               20000, 25000]
NO_WIND = {12600}


def interp(knots, h, column=1):
    for (h0, *a), (h1, *b) in zip(knots, knots[1:]):
        if h0 <= h <= h1:
            f = (h - h0) / (h1 - h0)
            return a[column - 1] + f * (b[column - 1] - a[column - 1])
    raise ValueError(h)


def wind(h):
    """Direction (from, deg) and speed (kt), interpolated as components."""
    for (h0, d0, s0), (h1, d1, s1) in zip(WIND_KNOTS, WIND_KNOTS[1:]):
        if h0 <= h <= h1:
            f = (h - h0) / (h1 - h0)
            u = -((1 - f) * s0 * math.sin(math.radians(d0)) + f * s1 * math.sin(math.radians(d1)))
            v = -((1 - f) * s0 * math.cos(math.radians(d0)) + f * s1 * math.cos(math.radians(d1)))
            return math.degrees(math.atan2(-u, -v)) % 360.0, math.hypot(u, v)
    raise ValueError(h)


def es_hpa(t_c):
    return 6.112 * math.exp(17.67 * t_c / (t_c + 243.5))  # Bolton (1980) eq. 10


def vapour_hpa(h):
    return interp(RH_KNOTS, h) / 100.0 * es_hpa(interp(T_KNOTS, h))


def virtual_k(h, p_hpa):
    t = interp(T_KNOTS, h) + 273.15
    return t / (1.0 - vapour_hpa(h) / p_hpa * (1.0 - EPS))


def pressure_profile():
    """(H, p) every 10 m' from -100 m' to 32 km', integrated from the surface both ways."""
    def step(h, p, dh):
        # two passes: p at the step's end from the mean 1/T_v
        p1 = p * math.exp(-G0 * dh / (RD * virtual_k(h, p)))
        inv = 0.5 * (1.0 / virtual_k(h, p) + 1.0 / virtual_k(h + dh, p1))
        return p * math.exp(-G0 * dh * inv / RD)
    up = [(SURFACE_H, SURFACE_P)]
    while up[-1][0] < 32000:
        h, p = up[-1]
        up.append((h + 10.0, step(h, p, 10.0)))
    down = [(SURFACE_H, SURFACE_P)]
    while down[-1][0] > -100:
        h, p = down[-1]
        down.append((h - 10.0, step(h, p, -10.0)))
    return down[:0:-1] + up


PROFILE = pressure_profile()


def p_at(h):
    for (h0, p0), (h1, p1) in zip(PROFILE, PROFILE[1:]):
        if h0 <= h <= h1:
            return math.exp(math.log(p0) + (h - h0) / (h1 - h0) * (math.log(p1) - math.log(p0)))
    raise ValueError(h)


def h_at(p):
    for (h0, p0), (h1, p1) in zip(PROFILE, PROFILE[1:]):
        if p1 <= p <= p0:
            return h0 + (math.log(p) - math.log(p0)) / (math.log(p1) - math.log(p0)) * (h1 - h0)
    raise ValueError(p)


def field(value, fmt):
    return " " * 7 if value is None else (fmt % value).rjust(7)


def row(h, p, below_ground=False):
    if below_ground:
        return field(p, "%.1f") + field(round(h), "%d") + " " * 63
    t = interp(T_KNOTS, h)
    e = vapour_hpa(h)
    humid = p > 100.0
    if humid:
        x = math.log(e / 6.112)
        td = 243.5 * x / (17.67 - x)
        rh = round(100.0 * e / es_hpa(t))
        r = 0.622 * e / (p - e)
    else:
        td = rh = None
        r = 0.0
    tk = t + 273.15
    thta = tk * (1000.0 / p) ** 0.2854
    if humid:
        tl = 2840.0 / (3.5 * math.log(tk) - math.log(e) - 4.805) + 55.0
        thte = tk * (1000.0 / p) ** (0.2854 * (1 - 0.28 * r)) * math.exp(
            (3.376 / tl - 0.00254) * 1000.0 * r * (1 + 0.81 * r))
    else:
        thte = thta
    thtv = thta * (1.0 + 0.61 * r)
    if round(h) in NO_WIND:
        drct = sknt = None
    else:
        d, s = wind(h)
        drct, sknt = round(d) % 360, round(s)
    return (field(p, "%.1f") + field(round(h), "%d") + field(t, "%.1f") + field(td, "%.1f") +
            field(rh, "%d") + field(r * 1000.0 if humid else None, "%.2f") + field(drct, "%d") +
            field(sknt, "%d") + field(thta, "%.1f") + field(thte, "%.1f") + field(thtv, "%.1f"))


def main():
    levels = [(h_at(p), float(p)) for p in MANDATORY]
    levels += [(float(h), p_at(h)) for h in SIGNIFICANT]
    levels.append((SURFACE_H, SURFACE_P))
    levels.sort(key=lambda level: -level[1])
    dashes = "-" * 77
    print("<HTML>")
    print("<TITLE>University of Wyoming - Radiosonde Data</TITLE>")
    print('<BODY BGCOLOR="white">')
    print("<!-- SYNTHETIC example for sixdof (problems/weather/make_sounding.py): not a real "
          "observation -->")
    print("<H2>99999 SYN Synthetic Coast (example) Observations at 12Z 15 Sep 2021</H2>")
    print("<PRE>")
    print(dashes)
    print("   PRES   HGHT   TEMP   DWPT   RELH   MIXR   DRCT   SKNT   THTA   THTE   THTV")
    print("    hPa     m      C      C      %    g/kg    deg   knot     K      K      K ")
    print(dashes)
    for h, p in levels:
        print(row(h, p, below_ground=h < SURFACE_H).rstrip(" ") if h < SURFACE_H else row(h, p))
    print("</PRE><H3>Station information and sounding indices</H3><PRE>")
    print("                         Station identifier: SYN")
    print("                             Station number: 99999")
    print("                           Observation time: 210915/1200")
    print("                           Station latitude: 36.60")
    print("                          Station longitude: -121.90")
    print("                          Station elevation: 10.0")
    print("</PRE>")
    print("</BODY></HTML>")


if __name__ == "__main__":
    main()
