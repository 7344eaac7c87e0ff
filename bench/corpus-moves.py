#!/usr/bin/env python3
"""bench/corpus-moves.py OLD NEW [OLD NEW ...]: check that every number that changed between a recorded corpus output and a fresh one
moved by less than its error estimate (the larger of the old and the new one).
Quantities and the estimate that covers each:
  lam, P_over_PH                     error_estimate.lam
  a0_over_aH, a0(_m), alpha0, beta0  error_estimate.a0 (full problem; 0 for the simplified)
  pstar_max                          error_estimate.p_max
  p_max(_Pa)                         error_estimate.p_max + error_estimate.a0 (p_max = p* P/a0)
  P(_N_per_m)                        lam + a0 estimates (load-width: P from a0)
Not answers: n, rcond, time*, the estimates themselves, method, warnings count."""
import json, re, sys
COVER = {'lam': ['lam'], 'P_over_PH': ['lam'], 'a0_over_aH': ['a0'], 'a0': ['a0'], 'a0_m': ['a0'],
         'alpha0': ['a0'], 'beta0': ['a0'], 'pstar_max': ['p_max'], 'p_max': ['p_max', 'a0'],
         'p_max_Pa': ['p_max', 'a0'], 'P': ['lam', 'a0'], 'P_N_per_m': ['lam', 'a0']}
SKIP = {'n', 'rcond', 'time_s', 'time_microgeometry_s', 'method', 'warnings'}
def records(text):
    """(dict of name -> value) per solve: a JSON object, or a TSV row under its header."""
    body = text.split('--- stderr')[0]
    s = body.strip()
    if s.startswith('{'):
        d = json.loads(re.sub(r": T\b", ": 0", s))
        flat = {k: v for k, v in d.items() if not isinstance(v, (dict, list))}
        for k, v in d.get('error_estimate', {}).items(): flat['error_estimate.' + k] = v
        return [flat]
    lines = [l for l in body.splitlines() if l and not l.startswith('#')]
    hdr = lines[0].split('\t')
    out = []
    for l in lines[1:]:
        v = l.split('\t')
        row = {}
        for h, x in zip(hdr, v):
            try: row[h] = float(x)
            except ValueError: row[h] = x
        out.append(row)
    return out
worst = 0.0; changed = 0; bad = 0
for old_path, new_path in zip(sys.argv[1::2], sys.argv[2::2]):
    old, new = records(open(old_path).read()), records(open(new_path).read())
    assert len(old) == len(new), old_path
    for i, (o, n) in enumerate(zip(old, new)):
        for k, ov in o.items():
            nv = n.get(k)
            if k in SKIP or k.startswith('error_estimate') or not isinstance(ov, float if not isinstance(ov, int) else int):
                continue
            if not isinstance(ov, (int, float)) or ov == nv: continue
            rel = abs(nv - ov) / abs(ov)
            if rel <= 1e-14: continue
            changed += 1
            if k not in COVER: print(f'{old_path} row {i}: {k} changed by {rel:.2e}, no estimate covers it'); bad += 1; continue
            est = sum(max(o.get('error_estimate.' + c, 0) or 0, n.get('error_estimate.' + c, 0) or 0) for c in COVER[k])
            ratio = rel / est if est > 0 else float('inf')
            worst = max(worst, ratio)
            if ratio >= 1: bad += 1
            print(f'{old_path.split("/")[-1]} row {i}: {k} moved {rel:.2e}, estimate {est:.2e} (ratio {ratio:.3f}) {o.get("method","")}->{n.get("method","")}')
print(f'changed numbers {changed}, beyond their estimate {bad}, largest move/estimate {worst:.3f}')
sys.exit(1 if bad else 0)
