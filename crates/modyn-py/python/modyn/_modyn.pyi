"""Type stubs of the extension module (crates/modyn-py/src/lib.rs)."""

import os

import numpy as np
import numpy.typing as npt

class InputError(ValueError):
    """A model file modyn refuses; the fields are the CLI's."""

    file: str
    line: int
    column: int
    key: str | None
    value: str | None
    message: str

class ChainModel:
    """A serial chain, compiled once: its dynamics on numpy arrays (SI: m, rad, per s)."""

    @property
    def name(self) -> str: ...
    @property
    def dof(self) -> int: ...
    @property
    def coordinates(self) -> list[str]: ...
    def mass_matrix(self, q: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """M(q), (n, n), by CRBA."""
    def coriolis_matrix(self, q: npt.ArrayLike, qd: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """C(q, q̇), (n, n): C q̇ the velocity terms, Ṁ − 2C skew."""
    def gravity(self, q: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """g(q), (n,)."""
    def bias(self, q: npt.ArrayLike, qd: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """C(q, q̇) q̇ + g(q), (n,)."""
    def inverse_dynamics(self, q: npt.ArrayLike, qd: npt.ArrayLike, qdd: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """τ = M q̈ + C q̇ + g by RNEA, (n,)."""
    def forward_dynamics(self, q: npt.ArrayLike, qd: npt.ArrayLike, tau: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """q̈ = M⁻¹ (τ − C q̇ − g), (n,)."""
    def inverse_dynamics_batch(
        self, q: npt.NDArray[np.float64], qd: npt.NDArray[np.float64], qdd: npt.NDArray[np.float64]
    ) -> npt.NDArray[np.float64]:
        """RNEA over (N, n) arrays at once (GIL released, rows in parallel), (N, n) out."""

def load(path: str | os.PathLike[str]) -> ChainModel:
    """Loads and compiles a model file (TOML); a vehicle model raises TypeError (not wrapped yet)."""
