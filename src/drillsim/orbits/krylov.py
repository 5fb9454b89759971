"""Matrix-free linear algebra for the section maps: Arnoldi, GMRES, Newton-Krylov, eigenvalues.

The section map of the full model acts on a profile of several hundred values, but its
Jacobian has only a handful of eigenvalues that are not negligible (the torsional and
axial sticks reset most of the state every cycle).  So the Jacobian is never formed:
every product with a vector is one more run of the map by finite differences, and
Krylov methods need a few such runs where a dense Jacobian would need one per unknown.

Nothing here knows about the drill bit; the functions take a residual or a matrix-vector
product and return numbers.
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from collections.abc import Callable

__all__ = ["arnoldi", "gmres", "NewtonResult", "newton_krylov", "leading_eigenvalues",
           "difference_quotient", "eigenvector_near"]


def arnoldi(matvec: Callable[[np.ndarray], np.ndarray], start: np.ndarray, steps: int) -> tuple:
    """Arnoldi's process: an orthonormal Krylov basis and its Hessenberg matrix.

    Parameters
    ----------
    matvec : callable
        ``v -> A v``.
    start : ndarray, shape (n,)
        Nonzero starting vector.
    steps : int
        Number of products with ``A`` (the basis has at most ``steps + 1`` vectors).

    Returns
    -------
    basis : ndarray, shape (n, m)
    hessenberg : ndarray, shape (m, k)
        ``A basis[:, :k] = basis @ hessenberg`` with ``m = k + 1``; ``k <= steps`` is
        smaller when the space became invariant (a zero subdiagonal entry ends the
        process).
    """
    n = start.size
    basis = np.zeros((n, steps + 1))
    hessenberg = np.zeros((steps + 1, steps))
    basis[:, 0] = start / np.linalg.norm(start)
    k = 0
    for k in range(steps):
        w = matvec(basis[:, k])
        for _ in range(2):   # Gram-Schmidt twice: orthogonal to round-off
            c = basis[:, :k + 1].T @ w
            w = w - basis[:, :k + 1] @ c
            hessenberg[:k + 1, k] += c
        norm = np.linalg.norm(w)
        hessenberg[k + 1, k] = norm
        if norm <= 1e-14 * max(1.0, np.abs(hessenberg[:k + 1, k]).max()):
            return basis[:, :k + 2], hessenberg[:k + 2, :k + 1]
        basis[:, k + 1] = w / norm
    return basis, hessenberg


def gmres(matvec: Callable[[np.ndarray], np.ndarray], rhs: np.ndarray, rtol: float = 1e-3,
          max_steps: int = 60) -> tuple:
    """Solve ``A x = rhs`` by GMRES without restart; returns ``(x, relative residual, steps)``.

    The Krylov space is grown one product at a time until the least-squares residual is
    below ``rtol |rhs|`` or ``max_steps`` products have been made.
    """
    beta = np.linalg.norm(rhs)
    if beta == 0.0:
        return np.zeros_like(rhs), 0.0, 0
    n = rhs.size
    basis = np.zeros((n, max_steps + 1))
    hessenberg = np.zeros((max_steps + 1, max_steps))
    basis[:, 0] = rhs / beta
    y = np.zeros(0)
    relative = 1.0
    k = 0
    for k in range(1, max_steps + 1):
        w = matvec(basis[:, k - 1])
        for _ in range(2):
            c = basis[:, :k].T @ w
            w = w - basis[:, :k] @ c
            hessenberg[:k, k - 1] += c
        norm = np.linalg.norm(w)
        hessenberg[k, k - 1] = norm
        e1 = np.zeros(k + 1)
        e1[0] = beta
        y, *_ = np.linalg.lstsq(hessenberg[:k + 1, :k], e1, rcond=None)
        relative = np.linalg.norm(hessenberg[:k + 1, :k] @ y - e1) / beta
        if relative <= rtol or norm <= 1e-14 * beta:
            break
        basis[:, k] = w / norm
    return basis[:, :k] @ y, float(relative), k


def difference_quotient(function: Callable[[np.ndarray], np.ndarray], point: np.ndarray,
                        value: np.ndarray, direction: np.ndarray, scale: float) -> np.ndarray:
    """``(function(point + h direction) - value) / h`` with ``h = scale (1 + |point|) / |direction|``."""
    size = np.linalg.norm(direction)
    if size == 0.0:
        return np.zeros_like(value)
    h = scale * (1.0 + np.linalg.norm(point) / np.sqrt(point.size)) / size
    return (function(point + h * direction) - value) / h


@dataclasses.dataclass
class NewtonResult:
    """What :func:`newton_krylov` found.

    Attributes
    ----------
    x : ndarray
        The last iterate.
    residual : ndarray
        The residual there.
    norm : float
        Its max-norm.
    converged : bool
        ``norm < tol``.
    iterations : int
        Newton steps taken.
    evaluations : int
        Evaluations of the residual (each one run of the section map).
    history : list of float
        Max-norm of the residual after each step (the first entry is the guess's).
    """

    x: np.ndarray
    residual: np.ndarray
    norm: float
    converged: bool
    iterations: int
    evaluations: int
    history: list


def newton_krylov(residual: Callable[[np.ndarray], np.ndarray], guess: np.ndarray,
                  tol: float = 1e-10, max_iter: int = 12, fd_scale: float = 1e-7,
                  krylov_rtol: float = 1e-4, krylov_steps: int = 40,
                  value: np.ndarray | None = None,
                  step_errors: tuple[type[Exception], ...] = ()) -> NewtonResult:
    """Newton's method for ``residual(x) = 0`` with GMRES on finite-difference products.

    Each step solves ``J dx = -r`` to the relative accuracy ``krylov_rtol`` by GMRES, where
    ``J v`` is a forward difference of ``residual`` with the step
    ``fd_scale (1 + rms |x|) / |v|``.  A step that does not reduce the residual, or whose
    evaluation raises one of ``step_errors``, is halved (at most four times).  Stops when
    ``max |r| < tol``, after ``max_iter`` steps, or when no step helps (returned with
    ``converged=False``).

    Parameters
    ----------
    residual : callable
        ``x -> r``, both of the same size.  Exceptions other than ``step_errors``
        propagate.
    guess : ndarray
    value : ndarray, optional
        ``residual(guess)`` if already known.
    """
    x = np.array(guess, dtype=float)
    r = residual(x) if value is None else value
    evaluations = 1 if value is None else 0
    norm = float(np.max(np.abs(r))) if r.size else 0.0
    history = [norm]
    iterations = 0
    while norm >= tol and iterations < max_iter:
        counter = [0]

        def jv(v, x=x, r=r):
            counter[0] += 1
            return difference_quotient(residual, x, r, v, fd_scale)

        dx, _, _ = gmres(jv, -r, rtol=krylov_rtol, max_steps=min(krylov_steps, x.size))
        evaluations += counter[0]
        iterations += 1
        for _ in range(5):
            x_new = x + dx
            evaluations += 1
            try:
                r_new = residual(x_new)
            except step_errors:
                dx = 0.5 * dx
                continue
            norm_new = float(np.max(np.abs(r_new)))
            if norm_new < norm:
                break
            dx = 0.5 * dx
        else:
            break
        x, r, norm = x_new, r_new, norm_new
        history.append(norm)
    return NewtonResult(x=x, residual=r, norm=norm, converged=norm < tol,
                        iterations=iterations, evaluations=evaluations, history=history)


def leading_eigenvalues(matvec: Callable[[np.ndarray], np.ndarray], size: int, count: int = 6,
                        steps: int | None = None, seed: int = 0) -> tuple:
    """The eigenvalues of largest modulus of a matrix known through products, by Arnoldi.

    Parameters
    ----------
    matvec : callable
        ``v -> A v``.
    size : int
        Dimension of ``A``.
    count : int
        How many eigenvalues to return.
    steps : int, optional
        Arnoldi steps (default ``count + 10``, at most ``size``).
    seed : int
        Seed of the random starting vector.

    Returns
    -------
    values : ndarray of complex, shape (<= count,)
        Ritz values sorted by decreasing modulus.
    errors : ndarray, shape (<= count,)
        Their residual estimates ``|h_{k+1,k} y_k|`` (an upper bound of the distance to an
        eigenvalue for a normal matrix, an indication otherwise).
    """
    if size == 0:
        return np.zeros(0, dtype=complex), np.zeros(0)
    steps = min(size, count + 10 if steps is None else steps)
    start = np.random.default_rng(seed).standard_normal(size)
    basis, hessenberg = arnoldi(matvec, start, steps)
    k = hessenberg.shape[1]
    values, vectors = np.linalg.eig(hessenberg[:k, :k])
    errors = np.abs(hessenberg[k, k - 1] * vectors[-1, :]) if hessenberg.shape[0] > k \
        else np.zeros(k)
    order = np.argsort(-np.abs(values))[:count]
    return values[order], errors[order]


def eigenvector_near(matvec: Callable[[np.ndarray], np.ndarray], size: int, target: float,
                     steps: int = 12, seed: int = 0) -> tuple:
    """The real eigenvalue nearest ``target`` of a matrix known through products, and its vector.

    Arnoldi's method from a random vector (``steps`` products); the Ritz vector of the
    Ritz value nearest ``target`` is returned with unit 2-norm (real part: the value
    sought is real, e.g. the multiplier -1 of a period doubling).

    Returns
    -------
    value : float
    vector : ndarray, shape (size,)
    """
    start = np.random.default_rng(seed).standard_normal(size)
    basis, hessenberg = arnoldi(matvec, start, min(size, steps))
    k = hessenberg.shape[1]
    values, vectors = np.linalg.eig(hessenberg[:k, :k])
    i = int(np.argmin(np.abs(values - target)))
    vector = np.real(basis[:, :k] @ vectors[:, i])
    return float(np.real(values[i])), vector / np.linalg.norm(vector)
