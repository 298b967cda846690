"""Gymnasium's Box, Discrete and MultiDiscrete when gymnasium is importable, else small stand-ins
with the same attributes (shape, dtype, low, high, n, nvec) and methods (sample, contains, seed).
Gymnasium is not a Debian package, so formation_bench never needs it."""

import numpy as np

try:  # pragma: no cover - depends on the machine
    from gymnasium.spaces import Box, Discrete, MultiDiscrete  # noqa: F401

    GYMNASIUM = True
except ImportError:
    GYMNASIUM = False

    class Space:
        """What every space has: a shape, a dtype and a seedable generator."""

        def __init__(self, shape, dtype, seed=None):
            self.shape = tuple(shape)
            self.dtype = np.dtype(dtype)
            self._np_random = np.random.default_rng(seed)

        def seed(self, seed=None):
            self._np_random = np.random.default_rng(seed)
            return [seed]

        @property
        def np_random(self):
            return self._np_random

        def __contains__(self, x):
            return self.contains(x)

    class Box(Space):
        """A box of R^n, each coordinate within [low, high] (either may be infinite)."""

        def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
            dtype = np.dtype(dtype)
            if shape is None:
                shape = np.shape(low) if np.ndim(low) else np.shape(high)
            self.low = np.broadcast_to(np.asarray(low, dtype), shape).copy()
            self.high = np.broadcast_to(np.asarray(high, dtype), shape).copy()
            if np.any(self.low > self.high):
                raise ValueError("Box: low must not exceed high")
            super().__init__(shape, dtype, seed)

        def is_bounded(self, manner="both"):
            below, above = bool(np.all(np.isfinite(self.low))), bool(np.all(np.isfinite(self.high)))
            return {"both": below and above, "below": below, "above": above}[manner]

        def sample(self):
            lo = np.where(np.isfinite(self.low), self.low, -1.0)
            hi = np.where(np.isfinite(self.high), self.high, 1.0)
            lo = np.where(np.isfinite(self.low) | ~np.isfinite(self.high), lo, hi - 1.0)
            hi = np.where(np.isfinite(self.high) | ~np.isfinite(self.low), hi, lo + 1.0)
            return self.np_random.uniform(lo, hi, self.shape).astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            return bool(x.shape == self.shape and np.can_cast(x.dtype, self.dtype, "same_kind")
                        and np.all(x >= self.low) and np.all(x <= self.high))

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

        def __eq__(self, other):
            return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                    and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))

    class Discrete(Space):
        """The integers start, ..., start + n - 1."""

        def __init__(self, n, seed=None, start=0):
            if int(n) < 1:
                raise ValueError("Discrete: n must be positive")
            self.n = np.int64(n)
            self.start = np.int64(start)
            super().__init__((), np.int64, seed)

        def sample(self):
            return np.int64(self.start + self.np_random.integers(self.n))

        def contains(self, x):
            if isinstance(x, (bool, np.bool_)):
                return False
            if isinstance(x, (int, np.integer)) or (isinstance(x, np.ndarray) and x.shape == ()
                                                     and np.issubdtype(x.dtype, np.integer)):
                return bool(self.start <= int(x) < self.start + self.n)
            return False

        def __repr__(self):
            return f"Discrete({self.n})"

        def __eq__(self, other):
            return isinstance(other, Discrete) and self.n == other.n and self.start == other.start

    class MultiDiscrete(Space):
        """A vector of integers, coordinate i in [0, nvec[i])."""

        def __init__(self, nvec, dtype=np.int64, seed=None):
            self.nvec = np.asarray(nvec, dtype)
            super().__init__(self.nvec.shape, dtype, seed)

        def sample(self):
            return (self.np_random.random(self.nvec.shape) * self.nvec).astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            return bool(x.shape == self.shape and np.issubdtype(x.dtype, np.integer)
                        and np.all(x >= 0) and np.all(x < self.nvec))

        def __repr__(self):
            return f"MultiDiscrete({self.nvec})"
