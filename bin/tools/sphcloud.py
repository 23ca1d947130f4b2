# SPDX-License-Identifier: GPL-3.0-or-later (isphFsiFoam; see COPYING)
"""Read isphFsiFoam clouds (OpenFOAM ascii lagrangian fields) with plain python3.

    from sphcloud import Cloud, times
    c = Cloud(case, '0.1')        # c.x, c.U (lists of tuples), c.p, c.kind ...
"""
import math
import os
import re

_num = re.compile(r'[-+0-9.eE]+')


def _body(text):
    """The data part of an OpenFOAM file: after the FoamFile header."""
    i = text.find('FoamFile')
    if i >= 0:
        text = text[text.index('}', i) + 1:]
    # drop comments
    text = re.sub(r'//[^\n]*', '', text)
    return text


def read_field(path):
    """A scalar, label, vector or tensor field as a list (of floats or tuples).
    Handles the uniform form N{value} too."""
    with open(path) as f:
        text = _body(f.read())
    m = re.search(r'(\d+)\s*\{([^}]*)\}', text)
    if m and text.strip().startswith(m.group(0)[:len(m.group(1))]) and '(' not in text.split('{')[0]:
        n = int(m.group(1))
        v = m.group(2).strip()
        if v.startswith('('):
            val = tuple(float(a) for a in _num.findall(v))
        else:
            val = float(v)
        return [val] * n
    m = re.search(r'(\d+)\s*\(', text)
    if not m:
        return []
    n = int(m.group(1))
    inner = text[m.end():]
    if n == 0:
        return []
    if inner.lstrip().startswith('('):
        items = re.findall(r'\(([^()]*)\)([^(\n]*)', inner)[:n]
        return [tuple(float(a) for a in it[0].split()) for it in items]
    vals = inner[:inner.index(')')].split()
    return [float(v) for v in vals[:n]]


def times(case):
    """Written time directories of a case, sorted by value."""
    out = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        out.append((t, d))
    return [d for t, d in sorted(out)]


class Cloud:
    def __init__(self, case, time, name='sphCloud'):
        self.dir = os.path.join(case, time, 'lagrangian', name)
        self.time = float(time)
        self._cache = {}

    def has(self, field):
        return os.path.isfile(os.path.join(self.dir, field))

    def __getattr__(self, field):
        if field.startswith('_'):
            raise AttributeError(field)
        if field not in self._cache:
            name = 'positions' if field == 'x' else field
            path = os.path.join(self.dir, name)
            if not os.path.isfile(path):
                raise AttributeError(field)
            self._cache[field] = read_field(path)
        return self._cache[field]

    def __len__(self):
        return len(self.kind)


def bonds(x, members, dx):
    """Lattice-neighbour pairs (i, j, length) among the particles `members`
    of positions x (distance <= 1.01 dx): the bonds whose breaking
    (stretch) measures fracture."""
    cells = {}
    for i in members:
        p = x[i]
        cells.setdefault((int(math.floor(p[0] / dx)), int(math.floor(p[1] / dx)),
                          int(math.floor(p[2] / dx))), []).append(i)
    out = []
    for (a, b, c), here in cells.items():
        for da in (-1, 0, 1):
            for db in (-1, 0, 1):
                for dc in (-1, 0, 1):
                    for j in cells.get((a + da, b + db, c + dc), []):
                        for i in here:
                            if i < j and math.dist(x[i], x[j]) <= 1.01 * dx:
                                out.append((i, j, math.dist(x[i], x[j])))
    return out


def broken(x, bondList, stretch):
    """Number of bonds now longer than stretch times their first length."""
    return sum(1 for i, j, l0 in bondList if math.dist(x[i], x[j]) > stretch * l0)


def read_probe(path, column):
    """Time and one column of a sphParticleProbe file (rows t x y z Dx Dy
    Dz ...; column 4 is Dx, 5 is Dy)."""
    t, v = [], []
    with open(path) as f:
        for line in f:
            if line.startswith('#') or not line.strip():
                continue
            w = line.split()
            t.append(float(w[0]))
            v.append(float(w[column]))
    return t, v


def pairs_within(x, r):
    """Closest-pair distance and, per particle, the nearest distance (cell list)."""
    cells = {}
    for i, p in enumerate(x):
        cells.setdefault((int(math.floor(p[0] / r)), int(math.floor(p[1] / r)),
                          int(math.floor(p[2] / r))), []).append(i)
    nearest = [float('inf')] * len(x)
    for (a, b, c), members in cells.items():
        near = []
        for da in (-1, 0, 1):
            for db in (-1, 0, 1):
                for dc in (-1, 0, 1):
                    near += cells.get((a + da, b + db, c + dc), [])
        for i in members:
            for j in near:
                if j == i:
                    continue
                d = math.dist(x[i], x[j])
                if d < nearest[i]:
                    nearest[i] = d
    return nearest


def spacing(case):
    """The particle spacing of a case: constant/testSettings' if it sets
    one (a short run), else constant/sphProperties'."""
    for name in ('testSettings', 'sphProperties'):
        path = os.path.join(case, 'constant', name)
        if os.path.isfile(path):
            m = re.search(r'^\s*particleSpacing\s+([-+0-9.eE]+)\s*;',
                          _body(open(path).read()), re.M)
            if m:
                return float(m.group(1))
    raise ValueError('no particleSpacing in ' + case)


def face_gaps(case, planes):
    """Per written time after the first, the smallest distance of a fluid
    particle's centre (kind 0) to the planes, each a (point, unit normal
    into the water) pair: [(time, gap)]."""
    out = []
    for t in times(case)[1:]:
        c = Cloud(case, t)
        if not c.has('kind'):
            continue
        gaps = [min(sum((p[k] - q[k]) * n[k] for k in range(3)) for q, n in planes)
                for p, k in zip(c.x, c.kind) if int(k) == 0]
        if gaps:
            out.append((c.time, min(gaps)))
    return out


def check_faces(case, planes, least=0.5, tol=1e-3):
    """The wall condition's gate: no water centre closer than least dx to a
    face (a water particle's volume reaches half a spacing from its centre,
    so 0.5 dx is where it touches the face) at any written time, to tol dx
    of the written positions' and the lattice's rounding.  Prints the
    smallest gap; returns whether it holds."""
    dx = spacing(case)
    gaps = face_gaps(case, planes)
    if not gaps:
        print('ERROR no written cloud with a kind field in', case)
        return False
    t, g = min(gaps, key=lambda tg: tg[1])
    ok = g >= (least - tol) * dx
    print('  smallest distance of a water centre to a wall face: %.4f dx at'
          ' t = %g (at least %g dx) %s' % (g / dx, t, least, '' if ok else 'MISS'))
    return ok
