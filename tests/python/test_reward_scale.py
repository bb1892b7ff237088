"""The envs' reward_scale (learn/reward.hpp, docs/python.md): "none" (the default) is the raw weighted sum,
"interest-std" scales each scalar-route signal part's interest over its own running spread as the mix and the
actor-critic do, "return-std" scales the sum over the running spread of its discounted return; anything else
is a ValueError naming the three."""

import math

import numpy as np
import pytest

import autotelic

RATE, GAMMA = 0.01, 0.9  # ac.reward_rate and ac.gamma's defaults
MIN_SPREAD = 1e-6


class Spread:
    """The running spread of learn/reward.hpp, written out: rate max(RATE, 1/n), West's weighted variance."""

    def __init__(self):
        self.count, self.mean, self.variance, self.ret = 0, 0.0, 0.0, 0.0

    def add(self, x):
        self.count += 1
        a = max(RATE, 1.0 / self.count)
        d = x - self.mean
        self.mean += a * d
        self.variance = (1.0 - a) * (self.variance + a * d * d)
        sd = math.sqrt(self.variance)
        return sd if sd > MIN_SPREAD * (1.0 + abs(self.mean)) else 0.0

    def interest_std(self, r):
        sd = self.add(r)
        return r / sd if sd else 0.0

    def return_std(self, r):
        self.ret = GAMMA * self.ret + r
        sd = self.add(self.ret)
        return r / sd if sd else 0.0


def actions(n):
    return [(k * 7 + k // 13) % 9 for k in range(n)]


def test_the_default_is_the_raw_sum():
    a = autotelic.ArenaEnv(reward="score")
    b = autotelic.ArenaEnv(reward="score", reward_scale="none")
    a.reset(seed=1)
    b.reset(seed=1)
    assert a.reward_scale == "none" and a.reward_range == (0.0, 1.0)
    for level in actions(100):
        assert a.step(level)[1] == b.step(level)[1]


def test_interest_std_scales_a_signal_part_over_its_own_spread():
    raw = autotelic.ArenaEnv(reward="prediction-error")
    scaled = autotelic.ArenaEnv(reward="prediction-error", reward_scale="interest-std")
    assert scaled.reward_range == (-math.inf, math.inf)
    raw.reset(seed=3)
    scaled.reset(seed=3)
    spread, nonzero = Spread(), 0
    for level in actions(200):
        _, r, _, _, info = raw.step(level)
        _, s, _, _, _ = scaled.step(level)
        if info["tss"] == 0.0:  # a leg's first transition compares nothing
            assert s == 0.0
            continue
        expected = spread.interest_std(r)
        assert s == pytest.approx(expected, rel=1e-9, abs=1e-12)
        nonzero += expected != 0.0
    assert nonzero > 150


def test_return_std_scales_the_sum_over_the_spread_of_its_discounted_return_in_both_envs():
    raw = autotelic.ArenaEnv(reward="prediction-error")
    scaled = autotelic.VectorArenaEnv(1, reward="prediction-error", reward_scale="return-std", threads=1)
    assert scaled.reward_scale == "return-std"
    raw.reset(seed=5)
    scaled.reset(seed=5)
    spread, differ = Spread(), 0.0
    for level in actions(150):
        _, r, _, _, _ = raw.step(level)
        _, s, _, _, _ = scaled.step(np.array([level]))
        expected = spread.return_std(r)
        assert s[0] == pytest.approx(expected, rel=1e-9, abs=1e-12)
        differ += abs(s[0] - r)
    assert differ > 1.0
    scaled.close()


@pytest.mark.parametrize("make", [lambda v: autotelic.ArenaEnv(reward_scale=v),
                                  lambda v: autotelic.VectorArenaEnv(2, reward_scale=v, threads=1)])
@pytest.mark.parametrize("value", ["std", "Return-Std", "", None, 1])
def test_an_unknown_reward_scale_raises_value_error_naming_the_three(make, value):
    with pytest.raises(ValueError, match="reward_scale: expected one of 'none', 'interest-std', 'return-std'"):
        make(value)
