"""An independent numpy implementation of ndrender's Gaussian interpolations and of the
Bhattacharyya distance (method.md §4-5), used by the CLI-level reference checks.

Deliberately different formulations from the C++ code where one exists:
  paper:             R₀→₁^x through the complex eigen-decomposition of R (numpy.linalg.eig),
                     not the real Schur form;
  paper-matched:     the assignment by exhaustive search over permutations (n ≤ 8);
  affine-invariant:  Σ₀ (Σ₀⁻¹Σ₁)^x through the eigen-decomposition of the non-symmetric Σ₀⁻¹Σ₁;
  bures-wasserstein: T = Σ₁^½ (Σ₁^½ Σ₀ Σ₁^½)^-½ Σ₁^½ (the other closed form of the transport map);
  PCA:               eigen-decomposition of the D×D covariance of the union, not an SVD.
"""
import itertools

import numpy as np

METHODS = ["paper", "linear", "log-euclidean", "affine-invariant", "bures-wasserstein", "paper-matched"]
TIE_BREAK = 1e-10  # the C++ tie-break charge per pair off the diagonal (kMatchTieBreak)


def sym_fun(s, f):
    w, v = np.linalg.eigh(s)
    return (v * f(w)) @ v.T


def frame(cov):
    """Eigenvectors (columns) in descending eigenvalue order with det +1, and the eigenvalues."""
    w, v = np.linalg.eigh(cov)
    w, v = w[::-1], v[:, ::-1].copy()
    if np.linalg.det(v) < 0:
        v[:, -1] *= -1
    return v, w


def rotation_power(r, x):
    w, v = np.linalg.eig(r)
    rx = v @ np.diag(w.astype(complex) ** x) @ np.linalg.inv(v)
    assert np.abs(rx.imag).max() < 1e-9, "complex power did not come out real"
    return rx.real


def assignment(dots):
    """Exhaustive maximum of Σ|d_iπ(i)| − TIE_BREAK·#{i: π(i) ≠ i}."""
    n = dots.shape[0]
    a = np.abs(dots)
    best, best_perm = -np.inf, None
    for perm in itertools.permutations(range(n)):
        p = np.array(perm)
        score = a[np.arange(n), p].sum() - TIE_BREAK * np.count_nonzero(p != np.arange(n))
        if score > best:
            best, best_perm = score, p
    return best_perm


def permutation_sign(p):
    return np.linalg.det(np.eye(len(p))[:, p])


def paper(mu0, s0, mu1, s1, x, matched=False):
    e0, l0 = frame(s0)
    e1, l1 = frame(s1)
    n = len(mu0)
    p = assignment(e0.T @ e1) if matched else np.arange(n)
    e1, l1 = e1[:, p], l1[p]
    d = np.einsum("ij,ij->j", e0, e1)
    s = np.where(d < 0, -1.0, 1.0)
    if permutation_sign(p) * np.prod(s) < 0:
        # the smallest |d|, the last one on a tie
        k = max(range(n), key=lambda i: (-abs(d[i]), i))
        s[k] = -s[k]
    r = (e1 * s) @ e0.T
    ex = rotation_power(r, x) @ e0
    lx = ((1 - x) * np.sqrt(l0) + x * np.sqrt(l1)) ** 2
    return (ex * lx) @ ex.T


def interpolate(method, mu0, s0, mu1, s1, x):
    mu = (1 - x) * mu0 + x * mu1
    if method == "paper":
        s = paper(mu0, s0, mu1, s1, x)
    elif method == "paper-matched":
        s = paper(mu0, s0, mu1, s1, x, matched=True)
    elif method == "linear":
        s = (1 - x) * s0 + x * s1
    elif method == "log-euclidean":
        s = sym_fun((1 - x) * sym_fun(s0, np.log) + x * sym_fun(s1, np.log), np.exp)
    elif method == "affine-invariant":
        w, v = np.linalg.eig(np.linalg.solve(s0, s1))
        s = s0 @ (v @ np.diag(w.real ** x) @ np.linalg.inv(v)).real
    elif method == "bures-wasserstein":
        r1 = sym_fun(s1, np.sqrt)
        t = r1 @ sym_fun(r1 @ s0 @ r1, lambda w: 1 / np.sqrt(w)) @ r1
        a = (1 - x) * np.eye(len(mu0)) + x * t
        s = a @ s0 @ a
    else:
        raise ValueError(method)
    return mu, 0.5 * (s + s.T)


def bhattacharyya(mu0, s0, mu1, s1):
    sm = 0.5 * (s0 + s1)
    d = mu1 - mu0
    return (d @ np.linalg.solve(sm, d)) / 8 + 0.5 * (
        np.linalg.slogdet(sm)[1] - 0.5 * (np.linalg.slogdet(s0)[1] + np.linalg.slogdet(s1)[1]))


def pca_project(sets, k):
    """Projects every set onto the k leading principal directions of their union."""
    union = np.vstack(sets)
    mean = union.mean(axis=0)
    cov = np.cov(union, rowvar=False, ddof=1)
    w, v = np.linalg.eigh(cov)
    basis = v[:, ::-1][:, :k]
    return [(s - mean) @ basis for s in sets]


def fit(samples):
    return samples.mean(axis=0), np.cov(samples, rowvar=False, ddof=1)
