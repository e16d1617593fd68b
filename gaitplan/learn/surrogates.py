"""Learned models over the unit cube: a GP velocity surrogate, a binary in-bin kNN classifier
and a multi-output GP at fixed hyperparameters (GP-Elites').

All follow scikit-learn (constructor stores parameters, `fit` returns self, fitted state ends
in `_`); the first two wrap scikit-learn's own estimators, `SharedKernelGP` is plain numpy
with hyperparameters from a scikit-learn fit.
"""

from __future__ import annotations

import warnings

import numpy as np
import scipy.linalg
import scipy.optimize
from sklearn.exceptions import ConvergenceWarning
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import RBF, ConstantKernel, Kernel, WhiteKernel
from sklearn.neighbors import KNeighborsClassifier


def rbf_kernel(dim: int) -> Kernel:
    """Amplitude × anisotropic RBF + white noise (evaluations from different starts differ)."""
    return ConstantKernel(1.0, (1e-2, 1e2)) * RBF(np.full(dim, 0.3), (1e-2, 1e1)) + WhiteKernel(
        1e-2, (1e-6, 1.0)
    )


def _lbfgsb(obj_func, initial_theta, bounds, maxiter: int = 30):
    """Hyperparameter search for the GP: L-BFGS-B on the log marginal likelihood, few steps.

    A BO node refits often; a rough optimum of the kernel is worth far less than the time.
    """
    result = scipy.optimize.minimize(
        obj_func,
        initial_theta,
        method="L-BFGS-B",
        jac=True,
        bounds=bounds,
        options={"maxiter": maxiter},
    )
    return result.x, result.fun


class GPSurrogate:
    """GP regression of forward velocity (m/s) on unit-cube points.

    With `optimize=False` the kernel's hyperparameters are used as given (a cheap refit: one
    Cholesky factorisation), which is how a BO node refits between hyperparameter updates.
    """

    def __init__(self, kernel: Kernel | None = None, optimize: bool = True, random_state: int = 0):
        self.kernel = kernel
        self.optimize = optimize
        self.random_state = random_state

    def fit(self, X: np.ndarray, y: np.ndarray) -> GPSurrogate:
        X = np.asarray(X, dtype=float)
        kernel = self.kernel if self.kernel is not None else rbf_kernel(X.shape[1])
        gp = GaussianProcessRegressor(
            kernel=kernel,
            normalize_y=True,
            optimizer=_lbfgsb if self.optimize else None,
            random_state=self.random_state,
        )
        with warnings.catch_warnings():
            # Length scales at their bounds are expected for parameters that barely matter.
            warnings.simplefilter("ignore", ConvergenceWarning)
            self.gp_ = gp.fit(X, np.asarray(y, dtype=float))
        self.kernel_ = self.gp_.kernel_
        return self

    def predict(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Posterior mean and standard deviation ``(n,)``, ``(n,)`` in m/s."""
        return self.gp_.predict(np.asarray(X, dtype=float), return_std=True)


class BinClassifier:
    """Binary kNN classifier: will a unit-cube point land in bin `bin` (channel `bin`)?

    Trained on every published sample (all channels); with no positive sample yet it predicts
    probability 0 everywhere.
    """

    def __init__(self, bin: int, n_neighbors: int = 5):
        self.bin = bin
        self.n_neighbors = n_neighbors

    def fit(self, X: np.ndarray, channels: np.ndarray) -> BinClassifier:
        labels = np.asarray(channels) == self.bin
        self.n_samples_ = len(labels)
        self.n_positive_ = int(labels.sum())
        self.knn_ = None
        if 0 < self.n_positive_ < self.n_samples_:
            self.knn_ = KNeighborsClassifier(
                n_neighbors=min(self.n_neighbors, self.n_samples_), algorithm="brute"
            ).fit(np.asarray(X, dtype=float), labels)
        return self

    def predict_proba(self, X: np.ndarray) -> np.ndarray:
        """Probability ``(n,)`` that each point lands in the bin (fraction of in-bin neighbours)."""
        X = np.atleast_2d(np.asarray(X, dtype=float))
        if self.knn_ is None:
            return np.full(len(X), 1.0 if self.n_positive_ else 0.0)
        proba = self.knn_.predict_proba(X)
        return proba[:, list(self.knn_.classes_).index(True)]

    def predict(self, X: np.ndarray) -> np.ndarray:
        """Boolean ``(n,)``: predicted to land in the bin (a strict majority of neighbours)."""
        return self.predict_proba(X) > 0.5


class SharedKernelGP:
    """GP regression of several outputs that share one kernel, in plain numpy.

    The kernel is `rbf_kernel`'s (amplitude × anisotropic RBF + white noise); its
    hyperparameters come from a scikit-learn fit (`fit_kernel`, run rarely) and are fixed here,
    so a refit is one Cholesky factorisation and a prediction one triangular solve for all
    outputs together — what keeps an ask at a few milliseconds when every tell refits.
    Outputs are normalised per column (zero mean, unit variance) as scikit-learn's
    ``normalize_y`` does; predictive standard deviations include the noise term.
    """

    def __init__(self, kernel: Kernel):
        params = kernel.get_params()
        self.amplitude = float(params["k1__k1__constant_value"])
        self.length_scales = np.atleast_1d(np.asarray(params["k1__k2__length_scale"], dtype=float))
        self.noise = float(params["k2__noise_level"])

    @staticmethod
    def fit_kernel(X: np.ndarray, Y: np.ndarray) -> Kernel:
        """Hyperparameters for `rbf_kernel` by marginal likelihood on ``(n, dim)``, ``(n, m)``."""
        gp = GaussianProcessRegressor(
            kernel=rbf_kernel(X.shape[1]), normalize_y=True, optimizer=_lbfgsb, random_state=0
        )
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ConvergenceWarning)
            return gp.fit(np.asarray(X, dtype=float), np.asarray(Y, dtype=float)).kernel_

    def _cross(self, A: np.ndarray, B: np.ndarray) -> np.ndarray:
        a, b = A / self.length_scales, B / self.length_scales
        sq = (a * a).sum(1)[:, None] + (b * b).sum(1)[None, :] - 2.0 * a @ b.T
        return self.amplitude * np.exp(-0.5 * np.maximum(sq, 0.0))

    def fit(self, X: np.ndarray, Y: np.ndarray) -> SharedKernelGP:
        """`X` ``(n, dim)`` unit-cube points, `Y` ``(n, m)`` outputs."""
        self.X_ = np.asarray(X, dtype=float)
        Y = np.asarray(Y, dtype=float)
        self.y_mean_ = Y.mean(axis=0)
        self.y_std_ = np.where(Y.std(axis=0) > 0, Y.std(axis=0), 1.0)
        K = self._cross(self.X_, self.X_) + (self.noise + 1e-10) * np.eye(len(self.X_))
        self.L_ = np.linalg.cholesky(K)
        self.alpha_ = scipy.linalg.cho_solve((self.L_, True), (Y - self.y_mean_) / self.y_std_)
        return self

    def predict(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Posterior means and standard deviations, each ``(n, m)``, in the outputs' units."""
        Ks = self._cross(np.asarray(X, dtype=float), self.X_)
        mean = Ks @ self.alpha_
        v = scipy.linalg.solve_triangular(self.L_, Ks.T, lower=True)
        var = np.maximum(self.amplitude + self.noise - (v * v).sum(axis=0), 1e-12)
        return mean * self.y_std_ + self.y_mean_, np.sqrt(var)[:, None] * self.y_std_
