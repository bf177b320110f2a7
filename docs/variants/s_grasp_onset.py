#!/usr/bin/python3
"""[S] separability of the sizes once the grasp movement has started (orienting, lowering the arm).

  s_grasp_onset.py RECORD... [k=v]   (records of SMM_ENC_STEPS, the options of s_replay.py)

For each encounter with at least 3 circling steps before its first grasp: the steps 0-5, 5-10, 0-10,
10-20 and 20-30 after that circling. Read-outs trained on the learning phase and tested on the after
phase (AUC, small above large; centroid / mean of the small class / 7-NN), of the input (mirrored to
one contact side) and of the replayed map's share. Then steps 0-5 and 0-10 again with the map also
trained on the 10 steps after each circling. Needs numpy (/usr/bin/python3 on Debian).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np
from s_replay import DEF, load, mirrored_input, readouts, replay

WINDOWS = ((0, 5), (5, 5), (0, 10), (10, 10), (20, 10))


def after_circling(d, phase, offset, length):
    """(steps, is_small) per encounter of the phase: `length` steps from `offset` after its circling"""
    enc = d['enc']
    eid = np.cumsum(np.r_[1, np.diff(enc) != 0])  # a new encounter whenever the attended peg changes
    out = []
    for e in np.unique(eid[(d['phase'] == phase) & (enc >= 0)]):
        idx = np.nonzero(eid == e)[0]
        pre = idx[(d['circling'][idx] == 1) & (d['pre'][idx] == 1)]
        if len(pre) < 3:
            continue
        steps = idx[idx > pre[-1]][offset:offset + length]
        if len(steps) == length:
            out.append((steps, d['kind'][idx[0]] == 'small'))
    return out


def scores(d, share, offset, length, with_input=True):
    tr, te = after_circling(d, 1, offset, length), after_circling(d, 2, offset, length)
    y_tr, y_te = np.array([y for _, y in tr]), np.array([y for _, y in te])
    mean_share = lambda es: np.array([share[s].mean(0) for s, _ in es])
    r = readouts(mean_share(tr), y_tr, mean_share(te), y_te)
    return (readouts(mirrored_input(d, tr), y_tr, mirrored_input(d, te), y_te) + r) if with_input else r


def main():
    files = [a for a in sys.argv[1:] if '=' not in a]
    opts = {a.split('=')[0]: float(a.split('=')[1]) for a in sys.argv[1:] if '=' in a}
    unknown = sorted(set(opts) - set(DEF))
    if unknown or not files:
        print(f"s_grasp_onset.py: {'unknown option ' + ', '.join(unknown) if unknown else 'usage'}: see the top of "
              "this file", file=sys.stderr)
        sys.exit(2)
    share_of = lambda acts: acts / np.maximum(1e-6, acts.sum(1, keepdims=True))
    records = [load(f) for f in files]
    shares = [share_of(replay(d, opts)[1]) for d in records]
    for offset, length in WINDOWS:
        r = np.mean([scores(d, s, offset, length) for d, s in zip(records, shares)], 0)
        print(f"steps {offset}-{offset + length} after the circling: input {r[0]:.2f} / {r[1]:.2f} / {r[2]:.2f}, "
              f"map's share {r[3]:.2f} / {r[4]:.2f} / {r[5]:.2f}")
    for d in records:  # the map also trained on the 10 steps after each circling
        for phase in (1, 2):
            for s, _ in after_circling(d, phase, 0, 10):
                d['gate'][s] = 1.0
    shares = [share_of(replay(d, opts)[1]) for d in records]
    for offset, length in ((0, 5), (0, 10)):
        r = np.mean([scores(d, s, offset, length, False) for d, s in zip(records, shares)], 0)
        print(f"map trained there too, steps {offset}-{offset + length}: map's share {r[0]:.2f} / {r[1]:.2f} / {r[2]:.2f}")


if __name__ == '__main__':
    main()
