#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later (isphFsiFoam; see COPYING)
"""Dry-bed dam break check (doc/validation/damBreak.md).

Reference: validation/damBreak_frontPosition.csv, the experiments
of Martin & Moyce (1952,
Phil. Trans. R. Soc. A 244, two column sizes; Koshizuka & Oka 1996,
Nucl. Sci. Eng. 123).  Column L = 0.146 m, g = 9.81 m/s^2 (as in
constant/sphProperties).  The measure and the pass rule are in
bin/tools/frontcheck.py.  The water stays faceDistance = 0.25 dx (the wall
condition's default) off the tank's faces (sphcloud.check_faces).
"""
import os
import sys

sys.path.insert(0, os.path.join(os.environ['ISPH_PROJECT_DIR'], 'bin', 'tools'))
import frontcheck  # noqa: E402
import sphcloud  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
ok = frontcheck.check(os.path.dirname(here), L=0.146, g=9.81,
                      refPath=os.path.join(here, 'damBreak_frontPosition.csv'))
# The walls hold the water by themselves (the wall condition, no particle
# collisions): the tank's faces x = 0, x = 0.584 m, y = 0
# (constant/sphProperties)
faces = [((0, 0, 0), (1, 0, 0)), ((0.584, 0, 0), (-1, 0, 0)), ((0, 0, 0), (0, 1, 0))]
ok = sphcloud.check_faces(os.path.dirname(here), faces, least=0.25) and ok
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
