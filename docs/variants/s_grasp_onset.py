#!/usr/bin/python3
"""[S] separability of the sizes once the grasp movement has started (orienting, lowering the arm).

  s_grasp_onset.py RECORD... [k=v]   (records of SMM_ENC_STEPS, options of s_replay.py)

For each encounter with at least 3 circling steps before its first grasp, the steps 0-5, 5-10, 10-20
and 20-30 after that circling; read-outs trained on the learning phase, tested on the after phase
(AUC, small above large): of the input (mirrored to one contact side) and of the replayed map's
share. Then the same for steps 0-5 and 0-10 with the map also trained on the 10 steps after each
circling. Needs numpy (/usr/bin/python3 on Debian).
"""
import os
import sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np
from s_replay import load, replay, readouts, MIRROR
opts={}; files=[]
for a in sys.argv[1:]:
    if '=' in a: k,v=a.split('='); opts[k]=float(v)
    else: files.append(a)
def encs(d, phase, off, K):
    enc=d['enc']; eid=np.cumsum(np.r_[1,np.diff(enc)!=0])
    out=[]
    for e in np.unique(eid[(d['phase']==phase)&(enc>=0)]):
        idx=np.nonzero(eid==e)[0]
        pre=idx[(d['circling'][idx]==1)&(d['pre'][idx]==1)]
        if len(pre)<3: continue
        after=idx[idx>pre[-1]][off:off+K]
        if len(after)<K: continue
        out.append((after, d['kind'][idx[0]]=='small'))
    return out
for off,K in ((0,5),(5,5),(10,10),(20,10)):
    R=[]
    for f in files:
        d=load(f); G,acts=replay(d,opts)
        share=acts/np.maximum(1e-6,acts.sum(1,keepdims=True))
        tr,te=encs(d,1,off,K),encs(d,2,off,K)
        y_tr=np.array([y for _,y in tr]); y_te=np.array([y for _,y in te])
        def mi(es):
            out=[]
            for s,_ in es:
                m=d['x'][s].mean(0)
                if m[:3].sum()<m[3:6].sum(): m=np.r_[m[:8][MIRROR],-m[8:]]
                out.append(m)
            return np.array(out)
        ms=lambda es: np.array([share[s].mean(0) for s,_ in es])
        R.append(list(readouts(mi(tr),y_tr,mi(te),y_te))+list(readouts(ms(tr),y_tr,ms(te),y_te))+[len(te)])
    print(f"steps {off}..{off+K} after the circling: input c/s/7nn | share c/s/7nn | n_te:", ' '.join(f'{v:.2f}' for v in np.mean(R,0)))
print("-- SOM also trained on the 10 steps after each circling (gate 1 there):")
for off,K in ((0,5),(0,10)):
    R=[]
    for f in files:
        d=load(f)
        for ph in (1,2):
            for s,_ in encs(d,ph,0,10): d['gate'][s]=1.0
        G,acts=replay(d,opts)
        share=acts/np.maximum(1e-6,acts.sum(1,keepdims=True))
        tr,te=encs(d,1,off,K),encs(d,2,off,K)
        y_tr=np.array([y for _,y in tr]); y_te=np.array([y for _,y in te])
        ms=lambda es: np.array([share[s].mean(0) for s,_ in es])
        R.append(list(readouts(ms(tr),y_tr,ms(te),y_te)))
    print(f"steps {off}..{off+K}: share c/s/7nn:", ' '.join(f'{v:.2f}' for v in np.mean(R,0)))
