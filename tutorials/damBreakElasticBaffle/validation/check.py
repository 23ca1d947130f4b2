#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later (isphFsiFoam; see COPYING)
"""Seed case B check (doc/validation/damBreakElasticBaffle.md; Walhorn et al. 2005): dam
break on an elastic baffle, the horizontal displacement of the baffle's
top-left particle against four published solutions
(elasticBaffle_tipDisplacement.csv: Idelsohn et al. 2008 PFEM, Liu et al.
2013 SPH, Bogaers et al. 2016 FEM/FV, Sun et al. 2019 MPS-DEM).

Criteria of issue 3, asserted in the full run (./Allrun):
  - peak displacement inside 45-48 mm +- 10 % (40.5-52.8 mm);
  - time of the peak inside 0.22-0.26 s +- 0.03 s (0.19-0.29 s);
  - the motion starting (|Dx| > 1 mm) within 0.01 s of the references'
    range by the same measure (0.13-0.15 s);
  - up to t = 0.35 s the curve inside the references' range (min..max of
    the four at each 0.01 s) widened by TOL = 5 mm (about 10 % of the
    peak, chosen before measuring).
Reported: the RMS difference from the references' mean up to 0.35 s (the
error measure of the accuracy-cost study).
In the short run (./Allrun -test: 4 particles across the baffle, b/4, to
0.3 s) the same criteria, with the allowance of its spacing from the
spacing study (README.md, b/4 against b/8 with the same settings): the
peak at b/4 is 54.2 mm against 49.1 mm at b/8 (+5.1 mm), the curve 8.1 mm
out against 2.6 mm (+5.5 mm); so at b/4 the peak must lie in
40.5-57.9 mm (52.8 + 5.1; the coarse baffle overshoots, so the lower
bound stays) and the curve within TOL + 5.5 mm = 10.5 mm of the
references' range up to 0.3 s; the timing as above.
Writes validation/tip.dat and validation/tipDisplacement.png (gnuplot).
"""
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.environ['ISPH_PROJECT_DIR'], 'bin', 'tools'))
from sphcloud import read_probe  # noqa: E402

TOL = 0.005
# -test (b/4): the study's shift from b/8 (README.md): peak +5.1 mm, curve +5.5 mm
PEAK_B4, CURVE_B4 = 0.0051, 0.0055
here = os.path.dirname(os.path.abspath(__file__))
case = os.path.dirname(here)
test = '-test' in sys.argv

ref = {}
with open(os.path.join(here, 'elasticBaffle_tipDisplacement.csv')) as f:
    for line in f:
        if line.startswith('#') or line.startswith('t'):
            continue
        v = [float(a) for a in line.strip().split(',')]
        ref[round(v[0], 2)] = v[1:]

t, dx = read_probe(os.path.join(case, 'postProcessing', 'tip', '0', 'tip.dat'), 4)


def ours(tt):
    """Linear interpolation of our displacement at time tt."""
    for i in range(1, len(t)):
        if t[i] >= tt:
            a = (tt - t[i - 1]) / (t[i] - t[i - 1])
            return dx[i - 1] + a * (dx[i] - dx[i - 1])
    return float('nan')


ipk = max(range(len(dx)), key=lambda i: dx[i])
peak, tpeak = dx[ipk], t[ipk]
start = next((tt for tt, d in zip(t, dx) if abs(d) > 0.001), float('nan'))
# the same measure on each reference curve (0.01 s samples)
refStart = [next((tt for tt in sorted(ref) if abs(ref[tt][c]) > 0.001), float('nan'))
            for c in range(4)]
worst, worstT, sq, nsq = 0.0, None, 0.0, 0
for tt in sorted(ref):
    if tt > min(0.35, t[-1]) + 1e-9:
        break
    r = ref[tt]
    o = ours(tt)
    out = max(min(r) - o, o - max(r), 0.0)
    if out > worst:
        worst, worstT = out, tt
    sq += (o - sum(r) / len(r)) ** 2
    nsq += 1
rms = math.sqrt(sq / nsq) if nsq else float('nan')

print('damBreakElasticBaffle: %d steps to t = %.3f s' % (len(t), t[-1]))
print('  motion starts (|Dx| > 1 mm) at %.3f s (references %.2f-%.2f s by the same measure)'
      % (start, min(refStart), max(refStart)))
print('  peak %.1f mm at %.3f s (references 45-48 mm at 0.22-0.26 s)' % (1e3 * peak, tpeak))
print('  up to %.2f s: largest distance outside the references\' range %.1f mm%s (tolerance %.0f mm)'
      % (min(0.35, t[-1]), 1e3 * worst, ' at %.2f s' % worstT if worstT else '', 1e3 * TOL))
print('  RMS difference from the references\' mean up to %.2f s: %.1f mm' % (min(0.35, t[-1]), 1e3 * rms))
print('ERROR rms_tip_displacement_to_0.35s_m %.6g' % rms)
print('MEASURE peak_tip_displacement_m %.6g' % peak)
print('MEASURE peak_time_s %.4g' % tpeak)

ok = min(refStart) - 0.01 <= start <= max(refStart) + 0.01 and 0.19 <= tpeak <= 0.29
if test:
    ok = ok and 0.0405 <= peak <= 0.0528 + PEAK_B4 and worst <= TOL + CURVE_B4 and t[-1] >= 0.3 - 1e-9
    print('  asserted: timing, peak in 40.5-%.1f mm and the curve within %.1f mm to 0.3 s'
          ' (the full criteria with the b/4 allowance of the spacing study)'
          % (1e3 * (0.0528 + PEAK_B4), 1e3 * (TOL + CURVE_B4)))
else:
    ok = ok and 0.0405 <= peak <= 0.0528 and worst <= TOL and t[-1] >= 0.35
    print('  asserted: timing, peak, curve to 0.35 s')

with open(os.path.join(here, 'tip.dat'), 'w') as f:
    f.write('# t Dx_ours ref_min ref_max ref_mean\n')
    for tt in sorted(ref):
        if tt > t[-1]:
            break
        r = ref[tt]
        f.write('%.2f %.6f %.6f %.6f %.6f\n' % (tt, ours(tt), min(r), max(r), sum(r) / len(r)))
with open(os.path.join(here, 'references.dat'), 'w') as f:
    f.write('# t idelsohn2008 liu2013 bogaers2016 sun2019 [m]\n')
    for tt in sorted(ref):
        f.write('%.2f %s\n' % (tt, ' '.join('%.6f' % v for v in ref[tt])))
if shutil.which('gnuplot'):
    refs = os.path.join(here, 'references.dat')
    tip = os.path.join(case, 'postProcessing', 'tip', '0', 'tip.dat')
    names = ['Idelsohn 2008 PFEM', 'Liu 2013 SPH', 'Bogaers 2016 FEM/FV', 'Sun 2019 MPS-DEM']
    curves = ', '.join("'%s' using 1:%d with lines dt 2 title '%s'" % (refs, c + 2, n)
                       for c, n in enumerate(names))
    script = ("set terminal png size 900,500; set output '%s';"
              "set xlabel 't [s]'; set ylabel 'top-left horizontal displacement [m]'; set grid;"
              "set key top left; set title 'Dam break on an elastic baffle (seed case B)';"
              "plot %s, '%s' using 1:5 with lines lw 2 title 'isphFsiFoam'"
              % (os.path.join(here, 'tipDisplacement.png'), curves, tip))
    if subprocess.call(['gnuplot', '-e', script]) != 0:
        print('  (gnuplot failed: no plot)')
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
