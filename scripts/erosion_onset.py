#!/usr/bin/env python3
"""Erosion measures evaluated after the fact from a run's shell frames (docs/validation.md,
"Onset analysis"). Reads the `strain_ip<k>` fields (each through-thickness point's in-plane strain,
element frame) of every frame of RUN_DIR and prints, per frame, the largest over the elements
within --near of the impact axis of the strain averaged over a disk of --radius (each element
weighted by the share of its area inside the disk, from 4 x 4 samples of its bilinear map in the
initial configuration, as the solver's nonlocal erosion does; mirrored copies across the model's
symmetry planes included) for three
measures: MAT 58's ERODS > 0 (volume preserving), ERODS < 0 (full tensor, plane-stress e33 with
--nu) and the largest principal strain. Run it on a run made with erosion off (erods = 1) and frames
every few microseconds, and the velocity at which any ERODS would start failing a layer follows
for every measure at once. Standard library only (no numpy, no VTK): the frames are SoftImpact's
own VTU (appended raw, zlib, UInt64 headers).

    scripts/erosion_onset.py RUN_DIR --symmetry quarter|half|none [--radius 0.012] [--near 0.05]
"""
import argparse, glob, math, re, struct, sys, zlib

TYPES = {'Float64': 'd', 'Float32': 'f', 'Int64': 'q', 'Int32': 'i', 'UInt8': 'B', 'String': 'B',
         'UInt64': 'Q'}


def read_vtu(path, names):
    """The named arrays of one frame, as flat lists (vectors as lists of tuples)."""
    b = open(path, 'rb').read()
    i = b.index(b'<AppendedData')
    head, data = b[:i].decode('latin1'), b[b.index(b'_', i) + 1:]
    out = {}
    for m in re.finditer(r'<(?:DataArray|Array)([^>]*)>', head):
        a = m.group(1)
        nm, off = re.search(r'Name="([^"]*)"', a), re.search(r'offset="\s*(\d+)', a)
        if not (nm and off) or nm.group(1) not in names:
            continue
        o = int(off.group(1))
        nb = struct.unpack('<Q', data[o:o + 8])[0]
        sizes = struct.unpack('<%dQ' % nb, data[o + 24:o + 24 + 8 * nb])
        p, raw = o + 24 + 8 * nb, b''
        for s in sizes:
            raw += zlib.decompress(data[p:p + s])
            p += s
        c = TYPES[re.search(r'type="([^"]*)"', a).group(1)]
        v = list(struct.unpack('<%d%s' % (len(raw) // struct.calcsize(c), c), raw))
        nc = re.search(r'NumberOfComponents="(\d+)"', a)
        if nc:
            n = int(nc.group(1))
            v = [tuple(v[k:k + n]) for k in range(0, len(v), n)]
        out[nm.group(1)] = v
    return out


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def erods_pos(e11, e22, g):  # volume preserving: 2 eps in equal-biaxial stretch
    e12 = 0.5 * g
    return 2 / math.sqrt(3) * math.sqrt(max(0.0, e11 * e11 + e22 * e22 + e11 * e22 + e12 * e12))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('run')
    ap.add_argument('--symmetry', choices=['quarter', 'half', 'none'], required=True)
    ap.add_argument('--radius', type=float, default=0.012)
    ap.add_argument('--near', type=float, default=0.05, help='m from the impact axis (x = y = 0)')
    ap.add_argument('--nu', type=float, default=0.27, help='PRBA, for the ERODS < 0 e33')
    a = ap.parse_args()
    nu, R = a.nu, a.radius

    def erods_neg(e11, e22, g):  # full tensor, e33 from plane stress
        e33 = -nu / (1 - nu) * (e11 + e22)
        m = (e11 + e22 + e33) / 3
        return math.sqrt(2 / 3 * ((e11 - m)**2 + (e22 - m)**2 + (e33 - m)**2 + 0.5 * g * g))

    def principal(e11, e22, g):
        return 0.5 * (e11 + e22) + math.hypot(0.5 * (e11 - e22), 0.5 * g)

    measures = [('erods>0', erods_pos), ('erods<0', erods_neg), ('eps1', principal)]
    frames = sorted(glob.glob(a.run + '/shell_*.vtu'))
    if not frames:
        sys.exit('%s: no shell_*.vtu frames' % a.run)
    f0 = read_vtu(frames[0], {'Points', 'connectivity', 'strain_ip1'})
    if 'strain_ip1' not in f0:
        sys.exit('%s: the frames have no strain_ip<k> fields (a build before 2026-12-17)' % a.run)
    P, C = f0['Points'], f0['connectivity']
    cen = [[sum(P[C[4 * e + j]][i] for j in range(4)) / 4 for i in range(3)]
           for e in range(len(C) // 4)]
    layers = sum(1 for _ in re.finditer(r'Name="strain_ip\d+"',
                                        open(frames[0], 'rb').read(20000).decode('latin1')))
    mirrors = {'none': [(1, 1)], 'half': [(1, 1), (-1, 1)],
               'quarter': [(1, 1), (-1, 1), (1, -1), (-1, -1)]}[a.symmetry]
    near = [e for e, c in enumerate(cen) if math.hypot(c[0], c[1]) < a.near]
    # 4 x 4 samples of each element's bilinear map (area weighted), initial configuration
    samples = []
    for e in range(len(cen)):
        X = [P[C[4 * e + j]] for j in range(4)]
        pts = []
        for u in [(k + 0.5) / 4 for k in range(4)]:
            for v in [(k + 0.5) / 4 for k in range(4)]:
                N = [(1 - u) * (1 - v), u * (1 - v), u * v, (1 - u) * v]
                pts.append([sum(N[j] * X[j][i] for j in range(4)) for i in range(3)])
        A = 0.5 * math.sqrt(sum(c * c for c in cross(sub(X[2], X[0]), sub(X[3], X[1]))))
        samples.append((pts, A / 16))
    nb = {}
    for e in near:
        ce, w = cen[e], {}
        for j, cj in enumerate(cen):
            if (cj[0] - ce[0])**2 + (cj[1] - ce[1])**2 > (R + 0.02)**2 and all(
                    (cj[0] - sx * ce[0])**2 + (cj[1] - sy * ce[1])**2 > (R + 0.02)**2
                    for sx, sy in mirrors):
                continue
            pts, a_s = samples[j]
            for sx, sy in mirrors:
                n = sum(1 for q in pts if (q[0] - sx * ce[0])**2 + (q[1] - sy * ce[1])**2 +
                        (q[2] - ce[2])**2 <= R * R)
                if n:
                    w[j] = w.get(j, 0.0) + n * a_s
        tot = sum(w.values())
        nb[e] = {j: x / tot for j, x in w.items()}
    need = sorted(set(j for l in nb.values() for j in l))
    print('# %s: %d elements, %d within %.3f m, %.1f elements per disk of R = %.4f m, %d layers'
          % (a.run, len(cen), len(near), a.near, sum(map(len, nb.values())) / len(near), R, layers))
    print('# time_ms ' + ' '.join('%s_max' % n for n, _ in measures) + ' r_m')
    peak = [(0.0, 0.0)] * len(measures)
    for f in frames:
        d = read_vtu(f, {'TimeValue'} | {'strain_ip%d' % k for k in range(1, layers + 1)})
        t = d['TimeValue'][0]
        S = [d['strain_ip%d' % k] for k in range(1, layers + 1)]
        row, rmax = [], 0.0
        for i, (_, fn) in enumerate(measures):
            own = {j: [fn(*S[k][j]) for k in range(layers)] for j in need}
            best = (0.0, 0)
            for e in near:
                v = max(sum(w * own[j][k] for j, w in nb[e].items()) for k in range(layers))
                best = max(best, (v, e))
            row.append(best[0])
            if i == 0:
                rmax = math.hypot(cen[best[1]][0], cen[best[1]][1])
            if best[0] > peak[i][0]:
                peak[i] = (best[0], t)
        print('%.4f ' % (t * 1e3) + ' '.join('%.5f' % v for v in row) + ' %.4f' % rmax)
    print('# peaks: ' + ', '.join('%s %.5f at %.4f ms' % (m[0], p[0], p[1] * 1e3)
                                  for m, p in zip(measures, peak)))


if __name__ == '__main__':
    main()
