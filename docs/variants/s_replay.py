#!/usr/bin/python3
"""Offline replay of the [S] map (Eq. 3, Kohonen update, circling trace) and Eq. 4 on a recorded run.

Record (one file per trial; the file is appended to, so remove it first):
  SMM_ENC_STEPS=FILE build/tests/smm/smm_encounter_probe EXPERIMENT TRIAL 3 [key=value ...]
A record made with other map or Eq. 4 keys than the defaults needs the same values as options here
(e.g. beta=0.4 for model.smm_beta=0.4). The input scales are already in the record (its input and
initial weights are in the run's smm_ir_scale / smm_omega_scale units), so `scale` is relative to the run's scales.
With `model.eta=0` the recorded behaviour is the unlearned robot through all three phases (the map
still organizes, Eq. 4 is silent), so a learning rule can be replayed on the same experience.

  s_replay.py check FILE [k=v]          replay and compare the read-out with the one the model logged
  s_replay.py auc FILE... [k=v]         AUC (small above large) of the replayed read-out G, averaged
                                        over each encounter's circling before its first grasp
  s_replay.py separability FILE... [k=v]  what a read-out trained on the learning phase's encounters
                                        reaches on the after phase's: of the input (mirrored to one
                                        contact side) and of the replayed map's activity

Options k=v (defaults = the model's defaults):
  beta rate rate_final radius radius_final decay   the map (model.smm_beta, som_*)
  trace eta eps                                    the circling trace and Eq. 4 (model.trace_rate, eta, epsilon)
  scale      multiplies the input distance in Eq. 3 (0.5 = model.smm_ir_scale and smm_omega_scale doubled)
  contact    how the read-out is gated by the contact trace c: 1 = times c (the model); x < 1 = min(1, c / x)
  pre_share  1 = Eq. 4's presynaptic activity (and the trace) is each unit's share a_j / sum_k a_k
  fail_gain  > 0 = the avoid association learns from failed lifts (model.fail_value_gain); the read-out
             is then G - comp A (comp = model.assoc_competition)
  side       N = an N x N map with its own random initial weights (the recorded ones are 10 x 10)
  omega_w    weight of the angular velocity in Eq. 3's distance (1 = as the model)
  first      K = only encounters with at least K circling steps before the grasp, and only their first K
  oracle     1 = (auc) read out with w = the mean share over the small pegs' pre-grasp circling of the
             learning phase instead of Eq. 4
Needs python3-numpy (/usr/bin/python3 on Debian).
"""
import sys
try:
    import numpy as np
except ImportError:
    sys.exit('s_replay.py needs numpy: apt-get install python3-numpy, then run it with /usr/bin/python3')
from s_readouts import auc  # keep s_readouts.py beside this file

DEF = dict(beta=0.8, rate=0.1, rate_final=0.01, radius=3.0, radius_final=0.7, decay=2000.0, trace=0.2,
           eta=0.05, eps=0.02, scale=1.0, contact=1.0, pre_share=0, fail_gain=0.0, comp=1.0, oracle=0, side=0,
           omega_w=1.0)
MIRROR = [5, 4, 3, 2, 1, 0, 7, 6]  # IR sensors left <-> right


def load(path):
    with open(path) as f:
        m = f.readline().split()
        rows = [line.split() for line in f]
    if m[:1] != ['M'] or any(r[:1] == ['M'] for r in rows):
        print(f"{path}: not one SMM_ENC_STEPS record (the probe appends: remove the file before recording)",
              file=sys.stderr)
        sys.exit(2)
    num = np.array([[float(x) for x in r[:4] + r[5:]] for r in rows])
    dim = num.shape[1] - 14
    col = lambda i, t=np.float32: num[:, i].astype(t)
    return dict(phase=col(1, int), enc=col(3, int), kind=np.array([r[4] for r in rows]), circling=col(4, int),
                pre=col(5, int), gate=col(6), contact=num[:, 7], value=col(8), q=col(9), G=num[:, 10], F=col(11),
                L=col(12), A=num[:, 13], x=num[:, 14:].astype(np.float32),
                w0=np.array([float(x) for x in m[1:]], dtype=np.float32).reshape(-1, dim))


def replay(d, o):
    """the model's map, trace and Eq. 4 step by step (float32 as in the model); returns the read-out
    per step and each step's map activity a"""
    p = dict(DEF, **o)
    W = d['w0'].copy()
    cols = 10  # model.smm_cols
    if p['side']:  # a side x side map, drawn like the model's: uniform over IR 0..1023/64, omega +-3 units
        cols = int(p['side'])
        rng = np.random.default_rng(1)
        lo = np.r_[np.zeros(8), -3.0 * np.ones(W.shape[1] - 8)]
        hi = np.r_[np.full(8, 1023 / 64), 3.0 * np.ones(W.shape[1] - 8)]
        W = rng.uniform(lo, hi, (cols * cols, W.shape[1])).astype(np.float32)
    n = W.shape[0]
    row, col = np.divmod(np.arange(n), cols)
    dw = np.ones(W.shape[1], np.float32)
    dw[8:] = p['omega_w']  # weight of the angular velocity in the distance
    beta, scale2 = np.float32(p['beta']), np.float32(p['scale'] ** 2)
    eta, eps = np.float32(p['eta']), np.float32(p['eps'])
    act, trace, w, u = (np.zeros(n, np.float32) for _ in range(4))
    k = 0.0
    G = np.zeros(len(d['x']))
    acts = np.zeros((len(d['x']), n), np.float32)
    for t, x in enumerate(d['x']):
        act = beta * act + np.exp(np.float32(-0.5) * (((W - x) ** 2) * dw).sum(1) * scale2)  # [S] Eq. 3
        a = (np.float32(1) - beta) * act
        acts[t] = a
        learning = d['phase'][t] >= 1
        g = d['gate'][t]
        if learning and g > 0:  # Kohonen update, gated by circling
            decay = np.exp(-k / p['decay'])
            alpha = g * np.float32(p['rate_final'] + (p['rate'] - p['rate_final']) * decay)
            sigma = p['radius_final'] + (p['radius'] - p['radius_final']) * decay
            win = int(np.argmax(act))
            step = alpha * np.exp(-((row - row[win]) ** 2 + (col - col[win]) ** 2) / (2 * sigma * sigma)).astype(np.float32)
            step[step < 1e-7] = 0
            W += step[:, None] * (x - W)
            k += float(g)
        total = max(np.float32(1e-6), a.sum())
        pre_now = a / total if p['pre_share'] else a
        trace += np.float32(p['trace']) * g * (pre_now - trace)
        c = d['contact'][t]
        G[t] = (c if p['contact'] == 1 else min(1.0, c / p['contact'])) * float((w - np.float32(p['comp']) * u) @ a) / total
        if learning and d['value'][t] != 0:  # [S] Eq. 4, grasp association
            v, q = d['value'][t], d['q'][t]
            w += v * (eta * q * trace - eps * (q + trace) * w)
        f = np.float32(p['fail_gain']) * d['F'][t]
        if learning and f != 0:  # [S] Eq. 4, avoid association (second value system)
            L = d['L'][t]
            u += f * (eta * L * trace - eps * (L + trace) * u)
    return G, acts


def encounters(d, phase, first=0):
    """(steps, is_small) per encounter of the phase: its circling steps before the first grasp (>= 3);
    first > 0: only encounters with at least that many, and only their first ones"""
    enc = d['enc']
    eid = np.cumsum(np.r_[1, np.diff(enc) != 0])  # a new encounter whenever the attended peg changes
    sel = (d['phase'] == phase) & (d['circling'] == 1) & (d['pre'] == 1) & (enc >= 0)
    out = []
    for e in np.unique(eid[sel]):
        steps = np.nonzero(sel & (eid == e))[0]
        if len(steps) >= max(3, first):
            out.append((steps[:first] if first else steps, d['kind'][steps[0]] == 'small'))
    return out


def mirrored_input(d, es):
    """each encounter's mean input over its steps, mirrored so that the peg is on the left"""
    out = []
    for s, _ in es:
        m = d['x'][s].mean(0)
        if m[:3].sum() < m[3:6].sum():  # the peg on the right: mirror to the left
            m = np.r_[m[:8][MIRROR], -m[8:]]
        out.append(m)
    return np.array(out)


def readouts(feat_tr, y_tr, feat_te, y_te):
    """AUC on the test encounters of: centroid difference, mean of the small class, 7 nearest neighbours"""
    wc = feat_tr[y_tr].mean(0) - feat_tr[~y_tr].mean(0)
    ws = feat_tr[y_tr].mean(0)
    nn = np.argsort(((feat_te[:, None, :] - feat_tr[None, :, :]) ** 2).sum(2), 1)[:, :7]
    knn = y_tr[nn].mean(1)
    score = lambda s: auc(s[y_te], s[~y_te])
    return score(feat_te @ wc), score(feat_te @ ws), score(knn)


def main():
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    cmd, args = sys.argv[1], sys.argv[2:]
    files = [a for a in args if '=' not in a]
    opts = {a.split('=')[0]: float(a.split('=')[1]) for a in args if '=' in a}
    unknown = sorted(set(opts) - set(DEF) - {'first'})
    if cmd not in ('check', 'auc', 'separability') or unknown or not files:
        print(f"s_replay.py: {'unknown option ' + ', '.join(unknown) if unknown else 'usage'}: see the top of this file",
              file=sys.stderr)
        sys.exit(2)
    rows = []
    for f in files:
        d = load(f)
        G, acts = replay(d, opts)
        name = f.split('/')[-1]
        if cmd == 'check':
            logged = d['G'] - opts.get('comp', DEF['comp']) * d['A'] if opts.get('fail_gain') else d['G']
            print(f"{name}: {len(G)} steps, max |G - logged| {np.abs(G - logged).max():.3g} "
                  f"(logged max {np.abs(logged).max():.3g})")
            if not logged.any() and G.any():
                print("  the record's read-out is 0 throughout: made with model.eta=0? then pass eta=0")
            continue
        first = int(opts.get('first', 0))
        tr, te = encounters(d, 1, first), encounters(d, 2, first)
        y_tr, y_te = np.array([y for _, y in tr]), np.array([y for _, y in te])
        if cmd == 'auc':
            if opts.get('oracle'):
                share = acts / np.maximum(1e-6, acts.sum(1, keepdims=True))
                w = np.mean([share[s].mean(0) for s, y in tr if y], 0)
                G = share @ w
            s = np.array([G[st].mean() for st, _ in te])
            rows.append([auc(s[y_te], s[~y_te])])
            print(f"{name}: after phase {y_te.sum()} small / {(~y_te).sum()} large encounters, AUC {rows[-1][0]:.3f}, "
                  f"mean read-out small {s[y_te].mean():.4f} large {s[~y_te].mean():.4f}")
        elif cmd == 'separability':
            mean_input = lambda es: mirrored_input(d, es)
            share = acts / np.maximum(1e-6, acts.sum(1, keepdims=True))
            mean_share = lambda es: np.array([share[s].mean(0) for s, _ in es])
            r = readouts(mean_input(tr), y_tr, mean_input(te), y_te) + readouts(mean_share(tr), y_tr, mean_share(te), y_te)
            rows.append(r)
            print(f"{name}: {y_te.sum()} small / {(~y_te).sum()} large; input: centroid {r[0]:.2f} small-mean "
                  f"{r[1]:.2f} 7-NN {r[2]:.2f}; map share: centroid {r[3]:.2f} small-mean {r[4]:.2f} 7-NN {r[5]:.2f}")
    if rows:
        print('mean over files:', ' '.join(f'{v:.3f}' for v in np.nanmean(np.array(rows), 0)))


if __name__ == '__main__':
    main()
