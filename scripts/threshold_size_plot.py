#!/usr/bin/env python3
"""Threshold against element size (docs/validation.md, "Penetration thresholds"): each bracket
of docs/validation/threshold_size.csv (target, law, h_mm, lo_m_s = the fastest probe that held,
hi_m_s = the slowest that penetrated; hi empty: an arrow up from lo, lo empty: an arrow down from hi)
drawn as a vertical bar at its element size, one colour per target and law,
with the experiment's windows as bands. Standard library only; writes an SVG.

    scripts/threshold_size_plot.py docs/validation/threshold_size.csv -o docs/images/threshold_vs_size.svg
"""
import argparse, csv

W, H, L, R, T, B = 760, 470, 70, 220, 40, 60
WINDOWS = {'plate': (150, 161, '#1f77b4'), 'half-ring': (133, 138, '#d62728')}
COLOURS = {('plate', 'nonlocal'): '#1f77b4', ('plate', 'none'): '#7fb2e0',
           ('half-ring', 'nonlocal'): '#d62728', ('half-ring', 'none'): '#f0a0a0'}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('csv')
    ap.add_argument('-o', '--output', required=True)
    a = ap.parse_args()
    rows = [r for r in csv.DictReader(l for l in open(a.csv) if not l.startswith('#'))]
    vmin, vmax, hmin, hmax = 100.0, 170.0, 2.5, 6.5
    X = lambda h: L + (h - hmin) / (hmax - hmin) * (W - L - R)
    Y = lambda v: T + (vmax - v) / (vmax - vmin) * (H - T - B)
    s = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" '
         'font-size="13"><rect width="100%%" height="100%%" fill="white"/>' % (W, H)]
    s.append('<text x="%d" y="22" font-size="15" text-anchor="middle">Penetration threshold '
             'against shell element size (5 mm Euler cells)</text>' % ((W - R + L) / 2))
    for tgt, (lo, hi, c) in WINDOWS.items():  # experiment windows
        s.append('<rect x="%d" y="%.1f" width="%d" height="%.1f" fill="%s" fill-opacity="0.12"/>'
                 % (L, Y(hi), W - L - R, Y(lo) - Y(hi), c))
        s.append('<text x="%d" y="%.1f" fill="%s" font-size="11">experiment, %s</text>'
                 % (L + 4, Y(hi) + 12, c, tgt))
    for v in range(int(vmin), int(vmax) + 1, 10):  # axes
        s.append('<line x1="%d" x2="%d" y1="%.1f" y2="%.1f" stroke="#ddd"/>' % (L, W - R, Y(v), Y(v)))
        s.append('<text x="%d" y="%.1f" text-anchor="end">%d</text>' % (L - 6, Y(v) + 4, v))
    for h in (3, 4, 5, 6):
        s.append('<text x="%.1f" y="%d" text-anchor="middle">%d</text>' % (X(h), H - B + 18, h))
    s.append('<rect x="%d" y="%d" width="%d" height="%d" fill="none" stroke="black"/>'
             % (L, T, W - L - R, H - T - B))
    s.append('<text x="%.1f" y="%d" text-anchor="middle">shell element size h (mm)</text>'
             % ((W - R + L) / 2, H - 18))
    s.append('<text transform="translate(18,%d) rotate(-90)" text-anchor="middle">threshold '
             'velocity (m/s)</text>' % ((H - B + T) / 2))
    keys, off = [], {}
    for r in rows:
        k = (r['target'], r['law'])
        if k not in keys:
            keys.append(k)
    for i, k in enumerate(keys):
        off[k] = (i - (len(keys) - 1) / 2) * 7
    for r in rows:
        k, h = (r['target'], r['law']), float(r['h_mm'])
        c, x = COLOURS.get(k, 'black'), X(h) + off[k]
        lo = float(r['lo_m_s']) if r['lo_m_s'] else None
        hi = float(r['hi_m_s']) if r['hi_m_s'] else None
        if lo is not None and hi is not None:
            s.append('<line x1="%.1f" x2="%.1f" y1="%.1f" y2="%.1f" stroke="%s" stroke-width="5"/>'
                     % (x, x, Y(hi), Y(lo), c))
        elif hi is None:  # held at lo, not probed above: the threshold is above lo
            s.append('<line x1="%.1f" x2="%.1f" y1="%.1f" y2="%.1f" stroke="%s" stroke-width="2" '
                     'stroke-dasharray="4,3"/><path d="M%.1f %.1f l-5 8 h10 z" fill="%s"/>'
                     % (x, x, Y(lo), Y(lo) - 30, c, x, Y(lo) - 36, c))
        else:  # penetrated at hi, not probed below: the threshold is below hi
            s.append('<line x1="%.1f" x2="%.1f" y1="%.1f" y2="%.1f" stroke="%s" stroke-width="2" '
                     'stroke-dasharray="4,3"/><path d="M%.1f %.1f l-5 -8 h10 z" fill="%s"/>'
                     % (x, x, Y(hi), Y(hi) + 30, c, x, Y(hi) + 36, c))
    for i, k in enumerate(keys):  # legend
        y = T + 14 + 20 * i
        s.append('<line x1="%d" x2="%d" y1="%d" y2="%d" stroke="%s" stroke-width="5"/>'
                 % (W - R + 14, W - R + 34, y - 4, y - 4, COLOURS.get(k, 'black')))
        law = 'regularised (nonlocal)' if k[1] == 'nonlocal' else 'raw MAT 58 (local)'
        s.append('<text x="%d" y="%d">%s, %s</text>' % (W - R + 40, y, k[0], law))
    s.append('</svg>')
    open(a.output, 'w').write('\n'.join(s) + '\n')


if __name__ == '__main__':
    main()
