"""Minimal Box and Discrete spaces with the attributes of gymnasium's, for where gymnasium is not installed."""

from __future__ import annotations

from typing import Optional

import numpy as np


class Box:
    """A box of ``shape`` and ``dtype`` with bounds ``low`` and ``high`` (arrays of that shape)."""

    def __init__(self, low: float, high: float, shape: tuple, dtype=np.float32, seed: Optional[int] = None):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.full(self.shape, low, dtype=self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype)
        self.seed(seed)

    def seed(self, seed: Optional[int] = None) -> list:
        """Seeds the generator sample() draws from."""
        self.np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """A uniform point of the box."""
        return self.np_random.uniform(self.low, self.high, self.shape).astype(self.dtype)

    def contains(self, x) -> bool:
        """True when ``x`` has the box's shape, can be cast to its dtype and lies within its bounds."""
        a = np.asarray(x)
        return (a.shape == self.shape and np.can_cast(a.dtype, self.dtype, "same_kind")
                and bool(np.all(a >= self.low)) and bool(np.all(a <= self.high)))

    __contains__ = contains

    def __repr__(self) -> str:
        return f"Box({self.low.flat[0]}, {self.high.flat[0]}, {self.shape}, {self.dtype})"


class Discrete:
    """The integers 0 .. n - 1."""

    def __init__(self, n: int, seed: Optional[int] = None):
        self.n = int(n)
        self.start = 0
        self.shape = ()
        self.dtype = np.dtype(np.int64)
        self.seed(seed)

    def seed(self, seed: Optional[int] = None) -> list:
        """Seeds the generator sample() draws from."""
        self.np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self) -> int:
        """A uniform integer of the space."""
        return int(self.np_random.integers(self.n))

    def contains(self, x) -> bool:
        """True for an integer (Python or numpy, 0-d) in 0 .. n - 1."""
        if isinstance(x, (bool, np.bool_)):
            return False
        if isinstance(x, (int, np.integer)) or (isinstance(x, np.ndarray) and x.shape == () and np.issubdtype(x.dtype, np.integer)):
            return 0 <= int(x) < self.n
        return False

    __contains__ = contains

    def __repr__(self) -> str:
        return f"Discrete({self.n})"


class MultiDiscrete:
    """A vector of integers, entry i in 0 .. nvec[i] - 1 (an env's batched Discrete actions)."""

    def __init__(self, nvec, seed: Optional[int] = None):
        self.nvec = np.asarray(nvec, dtype=np.int64)
        self.shape = self.nvec.shape
        self.dtype = np.dtype(np.int64)
        self.seed(seed)

    def seed(self, seed: Optional[int] = None) -> list:
        """Seeds the generator sample() draws from."""
        self.np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """Uniform integers, one per entry."""
        return self.np_random.integers(0, self.nvec, self.shape, dtype=np.int64)

    def contains(self, x) -> bool:
        """True for an integer array of the space's shape with every entry in range."""
        a = np.asarray(x)
        return (a.shape == self.shape and np.issubdtype(a.dtype, np.integer)
                and bool(np.all(a >= 0)) and bool(np.all(a < self.nvec)))

    __contains__ = contains

    def __repr__(self) -> str:
        return f"MultiDiscrete({self.nvec.tolist()})"
