#!/usr/bin/env python3
"""bench/estimate-sim/sim-mapped.py — replays the mapped scheme's ladder (ladder.c with
scheme/mapped.c's table: start 16, the K >= 24 floor, pair and guard level, rate 8, cap 1.5, one
step) on the level sequences of collect-mapped.c, with the estimate rule of mapped_estimate
(2.5 max(d2, fastest d1), d1 + d2 where the differences grow, divided by (K/K_b)^12 - 1 in the
clean regime), and counts the cells where the estimate falls below the true error (the truth:
K = 192, its uncertainty |q_160 - q_192|; errors below 1e-13 (lam) and 1e-11 (p_max), the
rounding levels, do not count).  Usage: sim-mapped.py mapped.tsv [alpha_min beta_max]."""
import math, sys
Ks = [4, 8, 12, 16, 20, 24, 28, 32, 40, 48, 56, 64, 80, 96, 112, 128, 160, 192]
seq = [4, 8, 12, 16, 20, 24, 28, 32, 40, 48, 56, 64, 80, 96, 112, 128]
P_FAST = 12.0

def nxt(n): i = seq.index(n); return seq[i + 1] if i + 1 < len(seq) else None
def prv(n): i = seq.index(n); return seq[i - 1] if i > 0 else 2
def rel(a, b, m): return max(abs(a - b) / abs(a), 1e-15 * m)

def estimate(lv, m, clean):
    (nc, qc), (nb, qb) = lv[-1], lv[-2]
    d2, fl = rel(qc, qb, m), 1e-15 * m
    if len(lv) < 3: return 2.5 * d2
    na, qa = lv[-3]
    d1 = rel(qb, qa, m)
    if d2 >= d1: return 2.5 * (d1 + d2) if d1 > fl else 2.5 * d2
    fast = (nb ** -P_FAST - nc ** -P_FAST) / (na ** -P_FAST - nb ** -P_FAST)
    tail = (nc / nb) ** P_FAST - 1 if clean else 1.0
    return max(2.5 * max(d2, fast * d1) / tail, 2.5 * fl)

def ladder(lam, pm, a, b, tol, clean):
    n = 16
    while n < (24 if b >= 3e3 or a < 1e-3 else 0): n = nxt(n)
    while True:
        nc = prv(n); lv = [k for k in (prv(nc), nc, n) if k in lam]
        m = n + 1
        e1 = max(estimate([(k, lam[k]) for k in lv], m, clean), 1e-15 * n)
        e2 = max(estimate([(k, pm[k]) for k in lv], m, clean), 1e-15 * n)
        e = max(e1, e2)
        if e <= tol or n == seq[-1]: return n, e1, e2
        target, nn = min(n * (e / tol) ** 0.125, 1.5 * n), nxt(n)
        while nn is not None and nn < target and nxt(nn): nn = nxt(nn)
        if nxt(n) and nn <= (nxt(nxt(n)) or 10 ** 9): nn = nxt(n)
        n = nn

def main():
    amin, bmax = (float(sys.argv[2]), float(sys.argv[3])) if len(sys.argv) > 3 else (0.01, 100.0)
    cells = []
    for line in open(sys.argv[1]):
        f = line.split('\t'); v = [float(x) for x in f[3:]]
        cells.append((f[0], float(f[1]), float(f[2]), {K: v[2 * i] for i, K in enumerate(Ks)},
                      {K: v[2 * i + 1] for i, K in enumerate(Ks)}))
    for tol in (1e-6, 1e-8, 1e-10):
        bad, ratios = 0, []
        for tag, a, b, lam, pm in cells:
            n, e1, e2 = ladder(lam, pm, a, b, tol, a >= amin and b <= bmax)
            tl, tp = lam[192], pm[192]
            ul, up = abs(lam[160] - tl) / abs(tl) + 1e-14, abs(pm[160] - tp) / abs(tp) + 1e-14
            el, ep = abs(lam[n] - tl) / abs(tl), abs(pm[n] - tp) / abs(tp)
            if not ((el <= e1 + ul or el < 1e-13) and (ep <= e2 + up or ep < 1e-11)):
                bad += 1
                print('  below: %s alpha0 %.4g beta0 %.4g tol %g K %d' % (tag, a, b, tol, n))
            if el > 1e-13 and el > 10 * ul: ratios.append(e1 / el)
        ratios.sort()
        print('tol %g: %d cells, %d below the true error; lam estimate/error median %.1f over %d' %
              (tol, len(cells), bad, ratios[len(ratios) // 2] if ratios else float('nan'), len(ratios)))

main()
