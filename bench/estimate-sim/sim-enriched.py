#!/usr/bin/env python3
"""bench/estimate-sim/sim-enriched.py — replays the enriched scheme's ladder (ladder.c:
ic_estimate_pair with diff_estimate, start 15, n theta_edge >= 3, guard level, rate 8, cap 2,
one step) on the level sequences of collect-enriched.c, for the pair rule as the partner's
error and divided by (n/n_c)^P - 1 (scheme/spectral.c: tail_order = 5), and counts the cells
where the estimate of lam or p_max falls below the true error.
Usage: sim-enriched.py enriched.tsv"""
import math, sys
E=[8,11,15,19,23,27,31,35,39,43,47]
cells=[]
for line in open(sys.argv[1]):
    f=line.split('\t'); tag=f[0]; a=float(f[1]); b=float(f[2]); tl=float(f[3]); tp=float(f[4])
    v=[float(x) for x in f[5:]]
    lam={n:v[2*i] for i,n in enumerate(E)}; pm={n:v[2*i+1] for i,n in enumerate(E)}
    cells.append((tag,a,b,tl,tp,lam,pm))
def nxt(n): i=E.index(n); return E[i+1] if i+1<len(E) else None
def prv(n): i=E.index(n); return E[i-1] if i>0 else 6
def rel(a,b,m): d=abs(a-b)/abs(a); fl=1e-15*m; return max(d,fl)
PF=12.0
def diff_est(qc,qb,qa,na,nb,nc,p,f,m,tailP=None):
    d2=rel(qc,qb,m)
    if not na: return f*d2
    d1=rel(qb,qa,m); a,b,c=na,nb,nc
    pred=(b**-p-c**-p)/(a**-p-b**-p)
    if (qc-qb)*(qb-qa)<0: return f*max(d2,pred*d1)
    ratio=d2/d1
    fast=(b**-PF-c**-PF)/(a**-PF-b**-PF)
    div=max(1.0,(c/b)**tailP-1) if tailP else 1.0
    if ratio<fast: return f*fast*d1/div
    if ratio<=pred: return f*d2/div
    if ratio>=math.log(c/b)/math.log(b/a): return f*(d1+d2)
    lo,hi=0.0,p
    for it in range(60):
        mid=0.5*(lo+hi); r=(b**-mid-c**-mid)/(a**-mid-b**-mid)
        if r>ratio: lo=mid
        else: hi=mid
    return f*d2/((c/b)**(0.5*(lo+hi))-1)
def edge_width(a,b):
    w=1.0
    if a>0 and a<0.5: w=math.sqrt(2*a)
    if b>1 and 1/math.sqrt(b)<w: w=1/math.sqrt(b)
    return w
def run(cell,tol,tailP):
    tag,a,b,tl,tp,lam,pm=cell
    need=max(3.0/edge_width(a,b),15)
    if need>47: return None
    n=15
    while n<need: n=nxt(n)
    solved=set()
    while True:
        nc=prv(n); ncc=prv(nc)
        solved.add(nc); solved.add(n)
        m=n+1
        def est(prev):
            na=prev if prev else 0
            e1=diff_est(lam[n],lam[nc],lam[prev] if prev else lam[nc],na,nc,n,7.0,3.0,m,tailP)
            e2=diff_est(pm[n],pm[nc],pm[prev] if prev else pm[nc],na,nc,n,7.0,3.0,m,tailP)
            fl=1e-14*n*n*(1+b/2)
            return max(e1,fl),max(e2,fl)
        below=[k for k in solved if k<nc]
        prev=max(below) if below else None
        e1,e2=est(prev)
        if prev is None and ncc<nc and ncc>=6 and max(e1,e2)<=tol:
            solved.add(ncc); prev=ncc; e1,e2=est(prev)
        e=max(e1,e2)
        if e<=tol: return n,e1,e2,sum(k*k for k in solved)
        if n>=47: return None
        target=min(n*(e/tol)**(1/8.0),2*n); nn=nxt(n)
        while nn is not None and nn<target and nxt(nn): nn=nxt(nn)
        if nxt(n) and nn<=(nxt(nxt(n)) if nxt(nxt(n)) else 99): nn=nxt(n)
        n=min(nn,47)
def evaluate(tailP,label):
    print('==',label)
    for tol in (1e-4,1e-6,1e-8,1e-10):
        bad=0; rl=[]; cnt=0; cost=0; fails=0; pess=0; worst=0
        for c in cells:
            R=run(c,tol,tailP)
            if R is None: fails+=1; continue
            n,e1,e2,cs=R; tag,a,b,tl,tp,lam,pm=c
            el=abs(lam[n]-tl)/abs(tl); ep=abs(pm[n]-tp)/abs(tp)
            ok=(el<=e1+1e-14) and (ep<=e2+1e-13)
            if not ok:
                bad+=1
            worst=max(worst, el/e1)
            if el>1e-13: rl.append(e1/el)
            if e1>100*max(el,1e-12): pess+=1
            cnt+=1; cost+=cs
        rl.sort()
        print(' tol %g: cells %d (fall back %d) below truth %d (worst err/est %.2f) | lam est/err median %.1f min %.2f (%d) | >100x %d | mean cost %.0f'%(tol,cnt,fails,bad,worst,rl[len(rl)//2] if rl else float('nan'),rl[0] if rl else 0,len(rl),pess,cost/max(cnt,1)))
evaluate(None, 'the partner\'s error (no division)')
for P in (5, 6, 7, 8):
    evaluate(P, 'divided by (n/n_c)^%d - 1' % P)
