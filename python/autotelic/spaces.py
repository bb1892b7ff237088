"""Minimal Box, Discrete, MultiDiscrete and Dict spaces with the attributes of gymnasium's, for where gymnasium is
not installed."""

from __future__ import annotations

from collections.abc import Mapping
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


class Dict:
    """Named subspaces (an env's observation of several senses): ``spaces`` maps each name to its space, in
    the order given. Like gymnasium's Dict, its ``shape`` and ``dtype`` are None; it samples and checks dicts
    of its subspaces' points."""

    def __init__(self, spaces: Mapping, seed: Optional[int] = None):
        self.spaces = dict(spaces)
        self.shape = None
        self.dtype = None
        self.seed(seed)

    def seed(self, seed: Optional[int] = None) -> list:
        """Seeds every subspace from one generator seeded with ``seed`` (each subspace its own draw)."""
        self.np_random = np.random.default_rng(seed)
        seeds = [None if seed is None else int(self.np_random.integers(2**63)) for _ in self.spaces]
        for space, s in zip(self.spaces.values(), seeds):
            space.seed(s)
        return [seed] + seeds

    def sample(self) -> dict:
        """A dict of each subspace's sample."""
        return {name: space.sample() for name, space in self.spaces.items()}

    def contains(self, x) -> bool:
        """True for a mapping with the space's names, each value in its subspace."""
        return (isinstance(x, Mapping) and set(x) == set(self.spaces)
                and all(space.contains(x[name]) for name, space in self.spaces.items()))

    __contains__ = contains

    def __getitem__(self, name: str):
        return self.spaces[name]

    def __iter__(self):
        return iter(self.spaces)

    def __len__(self) -> int:
        return len(self.spaces)

    def keys(self):
        """The subspaces' names."""
        return self.spaces.keys()

    def items(self):
        """(name, subspace) pairs."""
        return self.spaces.items()

    def __repr__(self) -> str:
        return "Dict(" + ", ".join(f"{name!r}: {space!r}" for name, space in self.spaces.items()) + ")"
