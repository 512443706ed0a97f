"""Shared plotting for the figure notebooks: one function per family of figures.

The notebooks stay short stories (what the figure shows, how it compares with the
dissertation); the drawing code that several figures share lives here.
"""

from ..damping import LAWS

# How the lateral damping laws of chapter 4 are named in every legend (each law's declared label).
DAMPING_LABELS = {law.name: law.label for law in LAWS}
