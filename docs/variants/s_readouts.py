"""Shared by the [S] dev scripts s_pregrasp_separability.py, s_association_patterns.py and s_replay.py (needs numpy):
balanced leave-one-out accuracy of simple read-outs, and the AUC."""
import numpy as np


def predict(X, y, i, kind):
    """Class of X[i] from all other rows: nearest centroid, LDA or 7 nearest neighbours."""
    keep = np.arange(len(y)) != i
    Xa, ya = X[keep], y[keep]
    mu = [Xa[ya == c].mean(0) for c in (0, 1)]
    if kind == "centroid":
        return int(np.sum((X[i] - mu[1]) ** 2) < np.sum((X[i] - mu[0]) ** 2))
    if kind == "lda":  # pooled covariance, 1 % shrinkage
        S = sum(np.cov(Xa[ya == c].T) * (np.sum(ya == c) - 1) for c in (0, 1)) / (len(ya) - 2)
        S += 0.01 * np.trace(S) / len(S) * np.eye(len(S))
        w = np.linalg.solve(S, mu[1] - mu[0])
        return int(X[i] @ w > w @ (mu[0] + mu[1]) / 2)
    d = np.sum((Xa - X[i]) ** 2, 1)  # 7 nearest, votes weighted by inverse class frequency
    near = ya[np.argsort(d)[:7]]
    return int(np.sum(near == 1) / np.sum(ya == 1) > np.sum(near == 0) / np.sum(ya == 0))


def loo(X, y, kind):
    """Balanced leave-one-out accuracy (chance 0.5)."""
    ok = np.array([predict(X, y, i, kind) == y[i] for i in range(len(y))])
    return 0.5 * (ok[y == 0].mean() + ok[y == 1].mean())


def auc(pos, neg):
    """P(a pos value > a neg value), ties count half."""
    pos, neg = np.array(pos)[:, None], np.array(neg)[None, :]
    return float(np.mean((pos > neg) + 0.5 * (pos == neg)))
