"""ctlib.rng: explicit seeds only, refused with the field named."""

import numpy as np
import pytest

from ctlib.errors import ParameterError
from ctlib.rng import check_seed, generator


def test_same_seed_same_stream_and_generator_passes_through():
    assert np.array_equal(generator(3).random(5), generator(3).random(5))
    g = np.random.default_rng(1)
    assert generator(g) is g
    assert check_seed(np.int64(4)) == 4 and type(check_seed(np.int64(4))) is int


@pytest.mark.parametrize("bad", [-1, 1.5, True, "7", None])
def test_bad_seeds_name_the_field(bad):
    with pytest.raises(ParameterError, match=r"^mc_seed: got"):
        generator(bad, name="mc_seed")
    with pytest.raises(ParameterError, match=r"^seed: got"):
        check_seed(bad)
