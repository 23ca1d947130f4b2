#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later (isphFsiFoam; see COPYING)
"""Seed case A check (doc/validation/damBreakObstacle.md): collapse of a water column
on a rigid obstacle (Koshizuka, Tamako & Oka 1995; the seed paper's Fig. 2).

Quantitative references available (doc/validation/damBreakObstacle.md):
  - before impact the front follows the dry dam break (case 2; the
    experiments in validation/damBreak_frontPosition.csv, Martin & Moyce
    1952 and Koshizuka & Oka 1996, column L = 0.146 m): it reaches the
    obstacle's left face x = 0.292 (Z/L = 2).  Measured at every step by
    the function object front (sphExtent: the largest x of the water,
    postProcessing/front/0/front.dat): the first time the water's front
    edge, its foremost particle's centre plus dx/2, reaches x = 0.292.
    Asserted inside the window of bin/tools/frontcheck.py's
    arrival_window: the experiments' envelope widened by their stated
    spread (5 % at T <= 2) reaches Z/L = 2 between t = 0.1338 and
    0.1569 s, and the experiments' gate released the column over up to
    5 ms (the dam break's own gate, tutorials/damBreak), so an
    instantaneous release may arrive up to 5 ms before: 0.1288-0.1569 s;
  - after impact a jet leaves the obstacle top upwards and to the right
    and reaches the right wall (x = 0.584) near t = 0.3 s: the first
    written time with water within 2 dx of the right wall must lie in
    0.25 .. 0.35 s, and water must be higher than the obstacle top
    (y > 0.048) to the right of it when it does.
The pictures at t = 0.1, 0.2, 0.3, 0.4 s (validation/snapshot_p_*.png)
are made by Allrun with bin/isphSnapshot for comparison with the seed
paper's Fig. 2 by eye: column collapsing (0.1), jet over the obstacle
(0.2), jet hitting the right wall (0.3), water falling back (0.4).
"""
import os
import sys

sys.path.insert(0, os.path.join(os.environ['ISPH_PROJECT_DIR'], 'bin', 'tools'))
from sphcloud import Cloud, times  # noqa: E402
import frontcheck  # noqa: E402

xObst, hObst, xWall = 0.292, 0.048, 0.584
here = os.path.dirname(os.path.abspath(__file__))
case = os.path.dirname(here)

ts = times(case)
c0 = Cloud(case, ts[0])
dx = 2 * min(c0.x[i][1] for i in range(len(c0.kind)) if c0.kind[i] == 0)

# The front at every step (sphExtent): first time the front edge xMax + dx/2
# reaches the obstacle's face, linear between the steps
arrival = None
frontFile = os.path.join(case, 'postProcessing', 'front', '0', 'front.dat')
steps = []
with open(frontFile) as f:
    for line in f:
        if line.strip() and not line.startswith('#'):
            v = line.split()
            steps.append((float(v[0]), float(v[3])))  # Time, xMax
for (t0, x0), (t1, x1) in zip(steps, steps[1:]):
    if x1 + 0.5 * dx >= xObst:
        if x0 + 0.5 * dx >= xObst or x1 <= x0:
            arrival = t0
        else:
            arrival = t0 + (t1 - t0) * (xObst - 0.5 * dx - x0) / (x1 - x0)
        break

reach = None
jetHigh = False
rows = []
for t in ts:
    c = Cloud(case, t)
    water = [c.x[i] for i in range(len(c.kind)) if c.kind[i] == 0]
    front = max(x[0] for x in water if x[0] < xObst + 1e-9) if water else 0
    xmax = max(x[0] for x in water)
    rows.append((c.time, front, xmax))
    if reach is None and xmax >= xWall - 2 * dx:
        reach = c.time
        jetHigh = any(x[0] > xObst and x[1] > hObst for x in water)

with open(os.path.join(here, 'front.dat'), 'w') as f:
    f.write('# t frontBeforeObstacle xmaxWater\n')
    for r in rows:
        f.write('%g %.5f %.5f\n' % r)

ok = True
lo, hi, why = frontcheck.arrival_window(
    os.path.join(here, 'damBreak_frontPosition.csv'), L=0.146, g=9.81, Z=xObst)
print('damBreakObstacle (dx = %.5g m):' % dx)
if arrival is None:
    print('  front never reached the obstacle: FAIL')
    ok = False
else:
    good = lo <= arrival <= hi
    ok = ok and good
    print('  front reaches x = %.3f at t = %.4f s (accepted %.4f-%.4f: %s)%s'
          % (xObst, arrival, lo, hi, why, '' if good else '  MISS'))
if reach is None:
    print('  water never reached the right wall by t = %g s: FAIL' % rows[-1][0])
    ok = False
else:
    good = 0.25 <= reach <= 0.35 and jetHigh
    ok = ok and good
    print('  water reaches the right wall at t = %.3f s (reference near 0.3, accepted 0.25-0.35), '
          'jet above the obstacle top: %s%s' % (reach, jetHigh, '' if good else '  MISS'))
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
