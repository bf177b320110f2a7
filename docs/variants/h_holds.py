#!/usr/bin/python3
"""[H] what the visual feature map codes during holds, from the per-step log of h_hold_texture_log.patch:

  H_LOG=-1 categorize run EXP ... 2> LOG   (H_LOG=K: trial K only), then  h_holds.py LOG

A hold = consecutive steps with an object glued in the gripper (ground truth, for scoring only); per hold
the mean V1 and V9 over its value-on steps: match (plain: V1 > V9 and V1 > 0.2; conductive: V9 > V1 and
V9 > 0.2), none (both <= 0.2) or wrong; holds without a value-on step are skipped. "first 10 holds per
trial" counts the first 10 counted holds of each trial, both kinds together. Needs numpy (/usr/bin/python3 on Debian).
"""
import sys, numpy as np, collections
rows=collections.defaultdict(list)
for l in open(sys.argv[1]):
    p=l.split()
    if p[0]!='H': continue
    rows[int(p[1])].append((int(p[2]),float(p[3]),float(p[4]),float(p[5]),float(p[6]),float(p[7]),p[8]))
stats=collections.Counter(); first=collections.Counter()
for t,rs in rows.items():
    rs.sort(); cur=None; buf=[]; n=0
    def flush():
        global n
        if not buf: return
        k=buf[0][6]; v=[b for b in buf if b[5]>0]
        if not v: return
        v1=np.mean([b[1] for b in v]); v9=np.mean([b[2] for b in v])
        c='match' if (k=='plain' and v1>v9 and v1>0.2) or (k=='conductive' and v9>v1 and v9>0.2) else ('none' if max(v1,v9)<=0.2 else 'wrong')
        stats[(k,c)]+=1
        n+=1
        if n<=10: first[(k,c)]+=1
    for r in rs:
        if r[6]!='-':
            if buf and buf[-1][6]!=r[6]: flush(); buf=[]
            buf.append(r)
        elif buf:
            flush(); buf=[]
    flush()
for k in ['plain','conductive']:
    tot=sum(stats[(k,c)] for c in ['match','wrong','none'])
    print(k,'holds',tot,' '.join('%s %d (%.0f%%)'%(c,stats[(k,c)],100*stats[(k,c)]/max(1,tot)) for c in ['match','wrong','none']),
          '| first 10 holds per trial:',' '.join('%s %d'%(c,first[(k,c)]) for c in ['match','wrong','none']))
