#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later (isphFsiFoam; see COPYING)
"""Stretched drop check (doc/validation/stretchedDrop.md).

Reference: Monaghan (1994), J. Comput. Phys. 110, 399-406, section 5: an
inviscid drop of radius R = 1 m, no gravity, started with u = -A0 x,
v = A0 y (A0 = 100 1/s), stays an ellipse x^2/a^2 + y^2/b^2 <= 1 with
u = -A x, v = A y, a b = R^2 (incompressible) and

    da/dt = -A a,   dA/dt = A^2 (a^2 - b^2)/(a^2 + b^2),

integrated here (RK4, 1e5 steps: converged to 1e-10).

Measured at every written time to t = 0.008 s:
  - the semi-axes from the second moments of the water, a = 2 sqrt(<x^2>),
    b = 2 sqrt(<y^2>) (exact for a uniform ellipse), each divided by its
    value at t = 0 and multiplied by R (the painted lattice disc's own
    moments differ from the circle's by O(dx/R)): within 1 % of a(t), b(t)
    (the issue's criterion at dx = R/50);
  - the surface whole and smooth: no water particle farther than 1 dx
    outside the ellipse of the measured a, b (no spray, no filaments: a
    smooth surface of particles lies within dx/2 of it), and no particle
    detected as free surface deeper inside it than the kernel's support
    radius (read from log.isphFsiFoam): the detection flags a particle
    whose support the surface cuts, so one deeper marks a hole or a torn
    surface layer.
Reported: the water's pressure in the inner half of the ellipse against the
exact p = P (1 - x^2/a^2 - y^2/b^2), P = rho a^2 (A^2 - dA/dt)/2.
Writes validation/semiAxes.dat and validation/semiAxes.png.
"""
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.environ['ISPH_PROJECT_DIR'], 'bin', 'tools'))
from sphcloud import Cloud, times  # noqa: E402

R, A0, rho = 1.0, 100.0, 1000.0
tolAxes = 0.01
outside = 1.0      # [dx]


def ode(tEnd, n=100000):
    """a(t), A(t) of Monaghan's ellipse ODE by RK4; returns a, b = R^2/a."""
    def f(y):
        a, A = y
        b = R * R / a
        return (-A * a, A * A * (a * a - b * b) / (a * a + b * b))
    y, h = (R, A0), tEnd / n
    for _ in range(n):
        k1 = f(y)
        k2 = f((y[0] + h / 2 * k1[0], y[1] + h / 2 * k1[1]))
        k3 = f((y[0] + h / 2 * k2[0], y[1] + h / 2 * k2[1]))
        k4 = f((y[0] + h * k3[0], y[1] + h * k3[1]))
        y = (y[0] + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]),
             y[1] + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]))
    return y[0], R * R / y[0], y[1]


case = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
allTimes = times(case)
inside = None
with open(os.path.join(case, 'log.isphFsiFoam')) as f:
    for line in f:
        m = re.search(r'particle spacing (\S+) m, .* with support (\S+) m', line)
        if m:
            inside = float(m.group(2)) / float(m.group(1))      # [dx]
            break
if inside is None:
    print('FAIL: no kernel support in log.isphFsiFoam')
    sys.exit(1)


def moments(c):
    water = [i for i in range(len(c.kind)) if c.kind[i] == 0]
    n = len(water)
    mx = sum(c.x[i][0] for i in water) / n
    my = sum(c.x[i][1] for i in water) / n
    sxx = sum((c.x[i][0] - mx) ** 2 for i in water) / n
    syy = sum((c.x[i][1] - my) ** 2 for i in water) / n
    return water, mx, my, 2 * math.sqrt(sxx), 2 * math.sqrt(syy)


c0 = Cloud(case, allTimes[0])
_, _, _, a00, b00 = moments(c0)
dx = min(abs(c0.x[i][0] - c0.x[j][0]) for i in range(1) for j in range(1, len(c0))
         if abs(c0.x[i][1] - c0.x[j][1]) < 1e-9 and abs(c0.x[i][0] - c0.x[j][0]) > 1e-9)
rows, worstA, worstOut, worstIn = [], 0.0, 0.0, 0.0
for t in allTimes:
    c = Cloud(case, t)
    water, mx, my, a, b = moments(c)
    a, b = a / a00 * R, b / b00 * R
    ae, be, A = ode(c.time) if c.time > 0 else (R, R, A0)
    # the exact pressure p = P (1 - x^2/a^2 - y^2/b^2), P = rho a^2 (A^2 - dA/dt)/2,
    # against the water's within half the ellipse (reported, not a gate)
    dA = A * A * (ae * ae - be * be) / (ae * ae + be * be)
    P = rho * ae * ae * (A * A - dA) / 2
    pc = [(c.p[i], P * (1 - ((c.x[i][0] - mx) / a) ** 2 - ((c.x[i][1] - my) / b) ** 2))
          for i in water if ((c.x[i][0] - mx) / a) ** 2 + ((c.x[i][1] - my) / b) ** 2 < 0.25] \
        if c.has('p') and c.time > 0 else []
    ep = (sum(q[0] for q in pc) / sum(q[1] for q in pc) - 1) if pc else 0.0
    ea, eb = a / ae - 1, b / be - 1
    # distance outside the measured ellipse, approximately (r_e - 1) times
    # the local radius, and the depth of the surface particles
    far, deep = 0.0, 0.0
    for i in water:
        x, y = c.x[i][0] - mx, c.x[i][1] - my
        re = math.sqrt((x / a) ** 2 + (y / b) ** 2)
        r = math.hypot(x, y)
        d = (re - 1) * r / re if re > 0 else -min(a, b)
        far = max(far, d / dx)
        if c.has('freeSurface') and c.freeSurface[i] == 1:
            deep = max(deep, -d / dx)
    rows.append((c.time, a, ae, b, be, ea, eb, far, deep, ep))
    worstA = max(worstA, abs(ea), abs(eb))
    worstOut, worstIn = max(worstOut, far), max(worstIn, deep)

out = os.path.join(case, 'validation', 'semiAxes.dat')
with open(out, 'w') as f:
    f.write('# t a a_exact b b_exact relErr_a relErr_b outside[dx] surfaceDepth[dx] relErr_p(inner half)\n')
    for r in rows:
        f.write('%g %.6g %.6g %.6g %.6g %.4g %.4g %.3g %.3g %.3g\n' % r)
for r in rows:
    print('t = %-6g a %.4f (%.4f)  b %.4f (%.4f)  error %+.2f %% %+.2f %%  outside %.2f dx  surface depth %.2f dx'
          '  pressure %+.1f %%' % (r[0], r[1], r[2], r[3], r[4], 100 * r[5], 100 * r[6], r[7], r[8], 100 * r[9]))
print('stretchedDrop: semi-axes worst %.2f %% (tolerance %.0f %%); outside the ellipse %.2f dx (<= %.1f);'
      ' surface particles down to %.2f dx (<= %.1f)'
      % (100 * worstA, 100 * tolAxes, worstOut, outside, worstIn, inside))
print('ERROR semi_axes_relative_error %.6g' % worstA)
try:
    subprocess.run(['gnuplot', '-e', '''
set terminal pngcairo size 800,500; set output "%s";
set xlabel "t [s]"; set ylabel "semi-axis [m]"; set key top left;
plot "%s" u 1:2 w p pt 7 t "a, isphFsiFoam", "" u 1:3 w l t "a, Monaghan 1994 ODE",
     "" u 1:4 w p pt 5 t "b, isphFsiFoam", "" u 1:5 w l t "b, ODE"
''' % (out.replace('.dat', '.png'), out)], check=False, capture_output=True)
except OSError:
    pass
ok = worstA <= tolAxes and worstOut <= outside and worstIn <= inside
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
