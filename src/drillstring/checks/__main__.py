"""``python -m drillstring.checks``: the figure checks' command line (:func:`drillstring.checks.cli.main`)."""

import sys

from .cli import main

sys.exit(main())
