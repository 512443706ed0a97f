"""``python -m drillstring``: the library's command line (:func:`drillstring.cli.main`)."""

import sys

from .cli import main

sys.exit(main())
