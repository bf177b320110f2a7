#!/usr/bin/python3
"""How well could anything tell a small from a large peg from what the [S] map is fed before a grasp?

Dev analysis, not part of the build (needs python3-numpy: apt-get install python3-numpy).
Input: the per-encounter lines that `smm_encounter_probe` appends to $SMM_ENC_INPUTS, e.g.
  SMM_ENC_INPUTS=/tmp/in0.txt build/tests/smm/smm_encounter_probe experiments/graspable-pegs.toml 0 3
  docs/variants/s_pregrasp_separability.py /tmp/in*.txt
Line: trial phase kind dir circ, 18 mean inputs over the circling, 18 last inputs, attempts,
circling steps before the first grasp movement, 18 mean inputs over those steps, 18 mean inputs
over the first 13 of them (SMM_ENC_FIRST; lines written before 15 Dec lack them), mean G and A (the
grasp and avoid association read-outs) over the pre-grasp steps (lines since 15 Dec, fifth session) (the map's input
is 9 wide with model.smm_omega_average: IR 0..7 / smm_ir_scale, mean omega / smm_omega_scale).
Inputs are mirrored to one contact side. Prints the balanced leave-one-out accuracy, large vs
small (chance 0.5), of a nearest-centroid, a linear discriminant (LDA) and a 7-nearest-neighbour
read-out: for the pre-grasp mean input and for the whole-encounter mean input, per phase (before /
learning / after; encounters with at least 5 such steps), and for the pre-grasp input by its length
in steps (5-19, 20-34, 35-59; all phases), and for the first 13 pre-grasp steps against all of them
(encounters with at least 13). Then, for the learning and after phases, how well the learned read-out
G - A itself tells the sizes apart (AUC, small above large) and whether it predicts a grasp attempt
within each size. Groups with fewer than 20 encounters or fewer than 5 of a size are skipped.
"""
import sys

import numpy as np

from s_readouts import auc, loo

MIRROR = [5, 4, 3, 2, 1, 0, 7, 6]
OFFSET = {"pre": 43, "whole": 5, "first": 61}


def features(t, block):
    x = np.array([float(v) for v in t[OFFSET[block]:OFFSET[block] + 9]])
    return x if int(t[3]) > 0 else np.concatenate([x[MIRROR], [-x[8]]])


def report(label, sel, block):
    y = np.array([int(t[2] == "small") for t in sel])
    if len(y) < 20 or min(y.sum(), len(y) - y.sum()) < 5:
        return
    X = np.array([features(t, block) for t in sel])
    acc = {k: loo(X, y, k) for k in ("centroid", "lda", "knn7")}
    print(f"{label:34s} n {len(y):4d} (small {y.sum():3d})  " + "  ".join(f"{k} {v:.2f}" for k, v in acc.items()))


rows = [line.split() for f in sys.argv[1:] for line in open(f)]
rows = [t for t in rows if len(t) >= 61]
for block, steps in (("pre", 42), ("whole", 4)):
    for phase, name in (("0", "before"), ("1", "learning"), ("2", "after")):
        report(f"{block}-grasp input, {name}" if block == "pre" else f"whole encounter, {name}",
               [t for t in rows if t[1] == phase and int(t[steps]) >= 5], block)
for lo, hi in ((5, 20), (20, 35), (35, 60)):
    report(f"pre-grasp input, {lo}..{hi - 1} steps", [t for t in rows if lo <= int(t[42]) < hi], "pre")
for phase, name in (("0", "before"), ("1", "learning"), ("2", "after")):
    sel = [t for t in rows if t[1] == phase and int(t[42]) >= 13 and len(t) >= 79]
    report(f"first 13 pre-grasp steps, {name}", sel, "first")
    report(f"all pre-grasp steps (same), {name}", sel, "pre")


# the learned read-out itself: mean G - A over the pre-grasp circling (lines written since 15 Dec, fifth session)
ga = [t for t in rows if len(t) >= 81 and int(t[42]) >= 5]
for phase, name in (("1", "learning"), ("2", "after")):
    d = {k: [float(t[79]) - float(t[80]) for t in ga if t[1] == phase and t[2] == k] for k in ("small", "large")}
    if min(len(v) for v in d.values()) >= 5:
        print(f"G - A before the grasp, {name}: small n {len(d['small'])} mean {np.mean(d['small']):+.3f}, large n "
              f"{len(d['large'])} mean {np.mean(d['large']):+.3f}, AUC small > large {auc(d['small'], d['large']):.2f}")
    for k in ("small", "large"):
        att = [float(t[79]) - float(t[80]) for t in ga if t[1] == phase and t[2] == k and int(t[41]) > 0]
        no = [float(t[79]) - float(t[80]) for t in ga if t[1] == phase and t[2] == k and int(t[41]) == 0]
        if min(len(att), len(no)) >= 5:
            print(f"  {k}: AUC of G - A, grasp attempted ({len(att)}) > not ({len(no)}): {auc(att, no):.2f}")
