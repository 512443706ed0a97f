"""The seeded ensembles (drillstring.ensembles): the members' starts and the keys of their records."""

import numpy as np

from drillstring.ensembles import ensemble_directions, ensemble_key


def test_the_ensemble_directions_come_from_one_seeded_stream():
    """The members' directions come from one seeded stream, whatever the batch."""
    alpha = ensemble_directions(8, 7)
    assert np.array_equal(alpha[:3], ensemble_directions(3, 7))  # member k's draw is the same in any size
    assert np.all((alpha >= 0) & (alpha < 2 * np.pi)) and np.unique(alpha).size == 8


def test_an_ensemble_is_keyed_by_its_case_and_any_law_but_rayleigh():
    """The keys the result files of earlier runs hold and the claims read (README, "Claims")."""
    assert ensemble_key("c220_60") == ensemble_key("c220_60", "rayleigh") == "c220_60"
    assert ensemble_key("c220_60", "adapted") == "c220_60/adapted"
