#!/usr/bin/python3
"""What do the [S] map's activity, its circling trace and its two associations hold, by peg size?

Dev analysis, not part of the build (needs python3-numpy). Input: the files that
`smm_encounter_probe` writes to $SMM_ENC_MAP, one per trial (map units differ between trials), e.g.
  SMM_ENC_MAP=/tmp/map0.txt build/tests/smm/smm_encounter_probe experiments/graspable-pegs.toml 0 3
  docs/variants/s_association_patterns.py /tmp/map0.txt
Encounter line: trial phase kind attempts circ, the map's normalized activity averaged over the
circling steps before the first grasp movement (units), the circling trace when that grasp starts
(units; zeros without one). Last lines "W" and "U": the grasp and avoid weights at the end.
Prints per trial: cos(W, U); for the learning and after phases the balanced leave-one-out accuracy, large vs small, of the
mean map activity (relative to its sum) and the AUC of the final read-out (W - U) . a; for the
learning phase, the traces at grasps: cosine of the two sizes' mean traces, and of W and U with
each, their effective number of units ((sum x)^2 / sum x^2), and how well single traces separate.
Groups with fewer than 20 encounters or fewer than 5 of a size are skipped.
"""
import sys

import numpy as np

from s_readouts import auc, loo


def cos(a, b):
    return float(a @ b / np.sqrt((a @ a) * (b @ b) + 1e-30))


def effective(v):
    return float(v.sum() ** 2 / max(np.sum(v ** 2), 1e-30))


def enough(y):
    return len(y) >= 20 and min(y.sum(), len(y) - y.sum()) >= 5


for name in sys.argv[1:]:
    rows = [line.split() for line in open(name)]
    W = np.array([float(x) for x in next(r for r in rows if r[0] == "W")[1:]])
    U = np.array([float(x) for x in next(r for r in rows if r[0] == "U")[1:]])
    n = len(W)
    enc = [r for r in rows if r[0] not in ("W", "U") and int(r[4]) >= 5]
    print(f"{name}: cos(W, U) {cos(W, U):.2f}, sum W {W.sum():.2f}, sum U {U.sum():.2f}, "
          f"effective units W {effective(W):.0f}, U {effective(U):.0f}")
    for phase, label in (("1", "learning"), ("2", "after")):  # before learning the map is still random
        e = [r for r in enc if r[1] == phase]
        y = np.array([int(r[2] == "small") for r in e])
        if not enough(y):
            continue
        X = np.array([[float(x) for x in r[5:5 + n]] for r in e])
        X = X / np.maximum(X.sum(1, keepdims=True), 1e-30)
        ga = X @ (W - U)
        print(f"  {label}: n {len(y)} (small {y.sum()}), map activity centroid {loo(X, y, 'centroid'):.2f} "
              f"knn7 {loo(X, y, 'knn7'):.2f}; (W - U) . a AUC small > large {auc(ga[y == 1], ga[y == 0]):.2f}")
        if phase != "1":
            continue
        T = np.array([[float(x) for x in r[5 + n:5 + 2 * n]] for r in e])
        has = T.sum(1) > 0
        T, yt = T[has], y[has]
        if min(yt.sum(), len(yt) - yt.sum()) < 5:
            continue
        ms, ml = T[yt == 1].mean(0), T[yt == 0].mean(0)
        Tn = T / T.sum(1, keepdims=True)
        print(f"    traces at grasps: small {yt.sum()}, large {len(yt) - yt.sum()}; cos(small, large) {cos(ms, ml):.2f}; "
              f"cos(W, small) {cos(W, ms):.2f}, cos(W, large) {cos(W, ml):.2f}; cos(U, small) {cos(U, ms):.2f}, "
              f"cos(U, large) {cos(U, ml):.2f}; effective units small {effective(ms):.0f}, large {effective(ml):.0f}; "
              f"single traces centroid {loo(Tn, yt, 'centroid'):.2f} knn7 {loo(Tn, yt, 'knn7'):.2f}")
