"""Monte Carlo over encoder error: intervals, reproducibility, and the swerveLifter's drift."""

from __future__ import annotations

import json
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from library.files import shipped_library
from library.model import Joint
from mrplan.io import dumps
from sim_drake.errors import SimError
from sim_drake.montecarlo import (
    IntervalMethod,
    SuccessCriteria,
    Uncertainty,
    clopper_pearson_interval,
    monte_carlo,
    wilson_interval,
)
from sim_drake.params import DEFAULT

LIB = shipped_library()


def test_clopper_pearson_matches_its_closed_forms():
    # k = 0 and k = n have closed forms: (1 - (alpha/2)^(1/n)) and its mirror
    lo, hi = clopper_pearson_interval(0, 10, 0.95)
    assert lo == 0.0 and hi == pytest.approx(1 - 0.025 ** (1 / 10), abs=1e-9)
    lo, hi = clopper_pearson_interval(10, 10, 0.95)
    assert hi == 1.0 and lo == pytest.approx(0.025 ** (1 / 10), abs=1e-9)
    # n = 1, k = 1: lower = alpha/2
    assert clopper_pearson_interval(1, 1, 0.9)[0] == pytest.approx(0.05, abs=1e-9)


def test_wilson_matches_its_formula_at_a_known_point():
    # 3 of 4 at 95 %: the score interval (Wilson 1927), computed by hand
    lo, hi = wilson_interval(3, 4, 0.95)
    assert (lo, hi) == (pytest.approx(0.30064, abs=1e-4), pytest.approx(0.95442, abs=1e-4))


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 60), st.data())
def test_intervals_contain_the_estimate_and_nest_by_confidence(n, data):
    k = data.draw(st.integers(0, n))
    p = k / n
    for f in (wilson_interval, clopper_pearson_interval):
        lo90, hi90 = f(k, n, 0.90)
        lo99, hi99 = f(k, n, 0.99)
        assert 0.0 <= lo99 <= lo90 <= p + 1e-12 and p - 1e-12 <= hi90 <= hi99 <= 1.0
        assert (lo90 == 0.0) == (k == 0) and (hi90 == 1.0) == (k == n)


def test_bad_interval_arguments_are_refused():
    with pytest.raises(SimError):
        wilson_interval(5, 4)
    with pytest.raises(SimError):
        clopper_pearson_interval(1, 2, 1.5)
    with pytest.raises(SimError):
        Uncertainty(encoder_sigma=-1.0)


def test_a_trial_is_reproducible_from_its_seed_and_independent_of_the_count():
    config = LIB.configuration("module1")
    behavior = LIB.behavior("module1", "drive")
    unc = Uncertainty(math.radians(3.0))
    a = monte_carlo(config, behavior, 2, uncertainty=unc, seed=7, duration=0.5)
    b = monte_carlo(config, behavior, 3, uncertainty=unc, seed=7, duration=0.5)
    assert a.runs[0].encoder_offsets == b.runs[0].encoder_offsets
    assert a.runs[1].displacement == b.runs[1].displacement
    c = monte_carlo(config, behavior, 2, uncertainty=unc, seed=8, duration=0.5)
    assert c.runs[0].encoder_offsets != a.runs[0].encoder_offsets
    assert a.successes == 2 and a.interval[1] == 1.0


@pytest.mark.slow
def test_the_swerve_lifter_drifts_with_steering_encoder_error():
    """The paper's waste-bin demo: misaligned steering makes the lifter drift (§V-B1)."""
    config = LIB.configuration("swerveLifter")
    behavior = LIB.behavior("swerveLifter", "drive")
    steps = []
    result = monte_carlo(config, behavior, 3, params=DEFAULT,
                         uncertainty=Uncertainty(math.radians(6.0), (Joint.PAN,)),
                         criteria=SuccessCriteria(max_drift=0.02, intact=False), seed=3,
                         duration=2.5, method=IntervalMethod.CLOPPER_PEARSON,
                         progress=lambda i, n: steps.append((i, n)))
    assert result.trials == 3 and 0 <= result.successes <= 3
    lo, hi = result.interval
    assert 0.0 <= lo <= result.probability <= hi <= 1.0 and hi - lo > 0.3  # 3 trials say little
    assert result.nominal_displacement[0] > 0.3  # it really drives
    assert all(set(t.encoder_offsets) <= {f"{m}.pan" for m in config.module_names}
               for t in result.runs)
    assert result.drift_max > 1e-3  # steering error moves it off the nominal line
    assert steps[0] == (0, 3) and steps[-1] == (3, 3)
    data = json.loads(dumps(result))
    assert data["method"] == "clopper-pearson" and len(data["runs"]) == 3
