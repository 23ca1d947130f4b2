#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later (isphFsiFoam; see COPYING)
"""The water's acceleration at t = 0+ in seed case C (doc/validation/
elasticBarLateralWave.md, "Before the wave"): the reference for the still
water ahead of the wave, independent of the SPH code.

The water starts at rest, incompressible and (for the first instants)
inviscid, so a = g - grad p / rho with div a = 0: P = p - rho g (d - y) is
harmonic, P = -rho g (d - y) on the free surfaces (p = 0: the layer's top
y = d for x > c, the column's top y = 2d and its side x = c), dP/dn = 0 on
the floor, the side walls and the bar (at rest and rigid at t = 0+), and
a = -grad P / rho.  Solved by second-order finite differences (SOR) on a
grid of spacing h; for small t the velocity is a t.  The geometry is
constant/sphProperties' (d = 0.096, c = 0.096, tank 0.48, bar
0.234-0.246 x 0-0.048).

Usage: validation/initialAcceleration.py [h]   (default 0.003 m)
Prints max |a| across the water at some x, and over x > 0.35 (the water
beyond the bar).  Beyond the bar h = 0.006 and 0.003 agree within 1 %:
max |a| = 0.018 m/s^2, max |u(0.01 s)| = 1.8e-4 m/s.
"""
import math
import sys

h = float(sys.argv[1]) if len(sys.argv) > 1 else 0.003
d, W, c, rho, g = 0.096, 0.48, 0.096, 1000.0, 9.81
bx0, bx1, bh = 0.234, 0.246, 0.048
nx, ny = int(round(W / h)), int(round(2 * d / h))
nd, nc = int(round(d / h)), int(round(c / h))


def water(i, j):
    x, y = i * h, j * h
    if i < 0 or i > nx or j < 0 or j > ny or (j > nd and i > nc):
        return False
    return not (bx0 < x < bx1 and y < bh)


def surface(i, j):
    """P on a free surface node, None elsewhere"""
    if j == ny and i <= nc:
        return rho * g * d
    if j == nd and i > nc:
        return 0.0
    if i == nc and j >= nd:
        return rho * g * (j * h - d)
    return None


P, fixed = {}, set()
for i in range(nx + 1):
    for j in range(ny + 1):
        if water(i, j):
            v = surface(i, j)
            P[(i, j)] = 0.0 if v is None else v
            if v is not None:
                fixed.add((i, j))
free = [k for k in P if k not in fixed]


def nb(i, j, di, dj):
    """The neighbour's P; across a wall its mirror image (dP/dn = 0)"""
    k = (i + di, j + dj)
    if k in P:
        return P[k]
    m = (i - di, j - dj)
    return P[m] if m in P else P[(i, j)]


res = 1.0
it = 0
while res > 1e-6 and it < 50000:
    res = 0.0
    for (i, j) in free:
        r = 0.25 * (nb(i, j, 1, 0) + nb(i, j, -1, 0) + nb(i, j, 0, 1) + nb(i, j, 0, -1)) - P[(i, j)]
        P[(i, j)] += 1.9 * r
        res = max(res, abs(r))
    it += 1


def acc(i, j):
    return (-(nb(i, j, 1, 0) - nb(i, j, -1, 0)) / (2 * h * rho),
            -(nb(i, j, 0, 1) - nb(i, j, 0, -1)) / (2 * h * rho))


print('h = %g m: %d SOR sweeps, last change %.1e Pa' % (h, it, res))
for x0 in (0.2, 0.25, 0.3, 0.35, 0.4, 0.45):
    a = max(math.hypot(*acc(i, j)) for (i, j) in P if abs(i * h - x0) < 0.5 * h)
    print('  x = %.2f m: max |a| %.3f m/s^2, |u| at 0.01 s %.2e m/s' % (x0, a, 0.01 * a))
a = max(math.hypot(*acc(i, j)) for (i, j) in P if i * h > 0.35)
print('  x > 0.35 m: max |a| %.4f m/s^2, |u| at 0.01 s %.2e m/s' % (a, 0.01 * a))
