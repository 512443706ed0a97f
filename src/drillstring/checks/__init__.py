"""Figure checks: the numbers behind every figure against committed baselines.

For each figure ``figures/<profile>/<name>.png`` the workflow also writes ``<name>.json`` with the data
plotted.  The checks compare every numeric value of that data with ``tests/baselines/<profile>/<name>.json``
under a stated tolerance policy, and check that the image exists, opens and has the baseline's pixel size.
They fail loudly, naming the figure, the quantity, the values and the rule that rejected them::

    python -m drillstring.checks --profile quick            # check
    python -m drillstring.checks --profile quick --explain  # the policy, and the rule of every quantity
    python -m drillstring.checks --profile quick --update   # regenerate the baselines

The policy (which rule compares which quantity, and how) is the data of :mod:`.policy`; the kinds of
comparison are :mod:`.kinds`; the command line and the baseline update are :mod:`.cli`.
"""

from __future__ import annotations

from pathlib import Path


def checkout_root() -> Path | None:
    """The checkout the baselines live in: the one whose ``src/drillstring`` this code is, else the working
    directory when it is a checkout (it has ``tests/baselines``); None for an installed package run elsewhere."""
    package = Path(__file__).resolve().parents[1]  # src/drillstring of a checkout
    if package.parent.name == "src" and (package.parents[1] / "tests" / "baselines").is_dir():
        return package.parents[1]
    cwd = Path.cwd()
    return cwd if (cwd / "tests" / "baselines").is_dir() else None


def root() -> Path:
    """Where ``figures/`` and ``tests/baselines/`` are looked for: the checkout, else the working directory
    (found when asked, so an import does not fix it)."""
    return checkout_root() or Path.cwd()


# the submodules import checkout_root and root from here, so they come after them
from .cli import (NOT_FIGURE_DATA, NothingToUpdate, check, explain, explain_policy, image_size,  # noqa: E402
                  main, update, update_baselines)
from .kinds import KINDS, compare, leaves  # noqa: E402
from .policy import DEFAULT, POLICY, TOLERANCES, Rule, UnmatchedQuantity, policy_for, tolerance  # noqa: E402

__all__ = ["DEFAULT", "KINDS", "NOT_FIGURE_DATA", "POLICY", "TOLERANCES", "NothingToUpdate", "Rule",
           "UnmatchedQuantity", "check", "checkout_root", "compare", "explain", "explain_policy", "image_size",
           "leaves", "main", "policy_for", "root", "tolerance", "update", "update_baselines"]
