# SPDX-License-Identifier: GPL-3.0-or-later (isphFsiFoam; see COPYING)
"""Front position of a dam break against Martin & Moyce (1952) and
Koshizuka & Oka (1996) (doc/validation/damBreak.md): shared by the tutorials
damBreak, damBreak3D and damBreakObstacle.

Measured: Z = the largest x of the water particles at each written time.

Two comparisons, for Tmin <= T <= Tmax (T = t sqrt(2 g / L)):
  - position: Z/L inside the envelope of the experiments at that T widened
    by the experimental spread stated with the data (5 % up to T = 2,
    growing linearly to 9 % at T = 3), reported at the written times;
    asserted through the delay below (the front of an instantaneous
    release runs ahead of these gate-released experiments);
  - study error (printed as "ERROR <measure> <value>" for bin/isphStudy):
    the RMS over those times of (Z/L - mean of the experiments at T)/mean;
  - the smallest delay of the time origin (a release that is not
    instantaneous) that would put every time inside the envelope: asserted
    at most maxDelay = 5 ms, the time a gate's release takes (the
    experiments' columns were released by removing a gate or diaphragm,
    not at once), so the position is gated up to that origin shift;
  - front speed: the least-squares slope d(Z/L)/dT over Tspeed <= T <= Tmax
    inside the range of the experiments' slopes over the same interval,
    widened by the same spread.  A time-origin offset such as a gate
    release does not change it.  Asserted.

arrival_window: the times at which the front reaches a given Z, by the
same envelope and delay (seed case A's front at its obstacle).
"""
import csv
import math
import os
import subprocess
import sys

from sphcloud import Cloud, times


def _interp(pts, T):
    pts = sorted(pts)
    if T < pts[0][0] or T > pts[-1][0]:
        return None
    for (t0, z0), (t1, z1) in zip(pts, pts[1:]):
        if t0 <= T <= t1:
            return z0 + (z1 - z0) * (T - t0) / (t1 - t0) if t1 > t0 else z0
    return pts[-1][1]


def _spread(T):
    return 0.05 if T <= 2 else 0.05 + 0.04 * (T - 2)


def read_reference(path):
    ref = {}
    with open(path) as f:
        for row in csv.reader(l for l in f if not l.startswith('#')):
            if row and row[0] != 'source':
                ref.setdefault(row[0], []).append((float(row[1]), float(row[2])))
    return ref


def _first_reach(curve, Z, T0=0.0, T1=6.0, dT=1e-4):
    """The first T in [T0, T1] at which curve(T) >= Z (None: never)."""
    n = int(round((T1 - T0) / dT))
    prev = None
    for k in range(n + 1):
        T = T0 + k * dT
        z = curve(T)
        if z is not None and z >= Z:
            if prev is None:
                return T
            # linear between the samples
            return T - dT + dT * (Z - prev) / (z - prev) if z > prev else T
        prev = z
    return None


def arrival_window(refPath, L, g, Z, maxDelay=0.005):
    """The accepted times [lo, hi] at which a front released at t = 0 may
    first reach Z (from the wall behind the column), with the window's
    derivation for the log: the envelope of the experiments widened by
    their stated spread (as in check) reaches Z/L first at T_lo (its upper
    edge) and last at T_hi (its lower edge); the release of the
    experiments' columns took up to maxDelay, so an instantaneous release
    may arrive up to maxDelay before T_lo.  lo = t(T_lo) - maxDelay,
    hi = t(T_hi)."""
    ref = read_reference(refPath)

    def edge(T, upper):
        refs = [v for v in (_interp(p, T) for p in ref.values()) if v is not None]
        if len(refs) < len(ref):
            return None  # outside the range of one of the experiments
        return max(refs) * (1 + _spread(T)) if upper else min(refs) * (1 - _spread(T))

    Tfirst = max(min(T for T, _ in p) for p in ref.values())
    Tlast = min(max(T for T, _ in p) for p in ref.values())
    Tlo = _first_reach(lambda T: edge(T, True), Z / L, Tfirst, Tlast)
    Thi = _first_reach(lambda T: edge(T, False), Z / L, Tfirst, Tlast)
    if Tlo is None or Thi is None:
        raise ValueError('Z/L = %g is outside the experiments (T %.2f-%.2f)'
                         % (Z / L, Tfirst, Tlast))
    s = math.sqrt(2 * g / L)
    why = ('the experiments\' envelope (spread %.0f-%.0f %%) reaches Z/L = %.3f at '
           'T = %.3f-%.3f (t = %.4f-%.4f s), less a release of up to %.0f ms'
           % (100 * _spread(Tlo), 100 * _spread(Thi), Z / L, Tlo, Thi, Tlo / s, Thi / s,
              1e3 * maxDelay))
    return Tlo / s - maxDelay, Thi / s, why


def front_history(case, xmax=None):
    """(t, Z) for each written time; Z = largest x of the water (kind 0)
    particles, below xmax if given (the part of the flow before an obstacle)."""
    out = []
    for t in times(case):
        c = Cloud(case, t)
        xs = [c.x[i][0] for i in range(len(c.kind)) if c.kind[i] == 0]
        if xmax is not None:
            xs = [x for x in xs if x < xmax]
        out.append((c.time, max(xs)))
    return out


def _slope(pts, T0, T1):
    sel = [(T, z) for T, z in pts if T0 <= T <= T1]
    if len(sel) < 2:
        return None
    n = len(sel)
    mt = sum(T for T, _ in sel) / n
    mz = sum(z for _, z in sel) / n
    den = sum((T - mt) ** 2 for T, _ in sel)
    return sum((T - mt) * (z - mz) for T, z in sel) / den if den > 0 else None


def check(case, L, g, refPath, Tmin=0.8, Tmax=2.5, Tspeed=1.5, name='damBreak',
          maxDelay=0.005):
    here = os.path.join(case, 'validation')
    ref = read_reference(refPath)
    rows = []
    refsAt = {}  # the experiments interpolated at each row's T
    for t, Z in front_history(case):
        T = t * math.sqrt(2 * g / L)
        refs = [v for v in (_interp(p, T) for p in ref.values()) if v is not None]
        lo = min(refs) * (1 - _spread(T)) if refs else float('nan')
        hi = max(refs) * (1 + _spread(T)) if refs else float('nan')
        rows.append((t, T, Z / L, lo, hi))
        refsAt[T] = refs

    out = os.path.join(here, 'front.dat')
    with open(out, 'w') as f:
        f.write('# t T Z/L refLow refHigh\n')
        for r in rows:
            f.write('%g %.4f %.4f %.4f %.4f\n' % r)

    checked = [r for r in rows if Tmin <= r[1] <= Tmax]
    bad = [r for r in checked if not (r[3] <= r[2] <= r[4])]
    worst = max((max(r[3] - r[2], r[2] - r[4]) / r[2] for r in checked), default=float('nan'))
    print('%s: %d written times with %.1f <= T <= %.1f' % (name, len(checked), Tmin, Tmax))
    for r in checked:
        print('  T = %.3f  Z/L = %.3f  reference envelope [%.3f, %.3f]%s'
              % (r[1], r[2], r[3], r[4], '' if r[3] <= r[2] <= r[4] else '  MISS'))
    print('  largest relative distance outside the envelope: %.3f (negative = inside)' % worst)
    # The study's error measure: RMS over the checked times of the relative
    # difference from the mean of the experiments available at that T
    devs = []
    for r in checked:
        refs = refsAt[r[1]]
        if refs:
            mean = sum(refs) / len(refs)
            devs.append((r[2] - mean) / mean)
    if devs:
        print('ERROR front_position_rms_relative_to_experiments_mean %.6g'
              % math.sqrt(sum(d * d for d in devs) / len(devs)))

    refDat = os.path.join(here, 'reference.dat')
    with open(refDat, 'w') as f:
        for src, pts in ref.items():
            f.write('# %s\n' % src)
            for T, z in sorted(pts):
                f.write('%g %g\n' % (T, z))
            f.write('\n\n')
    subprocess.run(['gnuplot', '-e', '''
set terminal pngcairo size 800,500; set output "%s";
set xlabel "T = t sqrt(2g/L)"; set ylabel "Z/L"; set key top left;
set title "%s: front position";
plot "%s" index 0 w p pt 4 t "Martin & Moyce a = 1.125 in",
     "" index 1 w p pt 6 t "Martin & Moyce a = 2.25 in",
     "" index 2 w p pt 8 t "Koshizuka & Oka 1996",
     "%s" u 2:3 w l lw 2 t "isphFsiFoam"
''' % (os.path.join(here, 'front.png'), name, refDat, out)], check=False, capture_output=True)

    # Front speed, insensitive to the time origin
    ours = _slope([(r[1], r[2]) for r in rows], Tspeed, Tmax)
    theirs = {}
    for src, pts in ref.items():
        # each experiment's slope over the points that bracket the interval
        inside = [p for p in sorted(pts) if Tspeed - 0.5 <= p[0] <= Tmax + 0.5]
        v = _slope(inside, -1e9, 1e9)
        if v is not None:
            theirs[src] = v
    sp = _spread(Tmax)
    lo, hi = min(theirs.values()) * (1 - sp), max(theirs.values()) * (1 + sp)
    print('  position inside the experimental envelope at %d of %d times (without a delay)'
          % (len(checked) - len(bad), len(checked)))
    # The delay of the time origin that would put every checked time inside
    # the envelope (the experiments' release is not instantaneous): Z taken
    # at T - shift against the envelope at T
    sim = [(r[1], r[2]) for r in rows]
    shift = None
    for k in range(0, 201):
        dT = 0.005 * k
        zs = [(_interp(sim, r[1] - dT), r) for r in checked]
        if all(z is not None and r[3] <= z <= r[4] for z, r in zs):
            shift = dT
            break
    delay = None if shift is None else shift / math.sqrt(2 * g / L)
    if shift is None:
        print('  no delay of the time origin up to T = 1 puts every time inside the envelope  MISS')
    else:
        print('  a delay of the time origin by T = %.3f (%.1f ms) puts every time inside the envelope'
              ' (at most %.0f ms: a gate\'s release)%s'
              % (shift, 1e3 * delay, 1e3 * maxDelay, '' if delay <= maxDelay + 1e-12 else '  MISS'))
    print('  front speed d(Z/L)/dT over %.1f <= T <= %.1f: %.3f; experiments %s; accepted [%.3f, %.3f]'
          % (Tspeed, Tmax, ours if ours is not None else float('nan'),
             ', '.join('%s %.3f' % kv for kv in sorted(theirs.items())), lo, hi))
    ok = ours is not None and lo <= ours <= hi and delay is not None and delay <= maxDelay + 1e-12
    print('PASS' if ok else 'FAIL')
    return ok
