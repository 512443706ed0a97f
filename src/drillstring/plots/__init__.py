"""Shared plotting for the figure notebooks: one function per family of figures.

The notebooks stay short stories (what the figure shows, how it compares with the
dissertation); the drawing code that several figures share lives here.
"""

# How the three lateral damping laws of chapter 4 are named in every legend.
DAMPING_LABELS = {"rayleigh": r"$C_{L_1}$ Rayleigh", "adapted": r"$C_{L_2}$ adapted Rayleigh",
                  "polynomial": r"$C_{L_3}$ polynomial"}
