"""Shared plotting for the figure notebooks: one function per family of figures.

The notebooks stay short stories (what the figure shows, how it compares with the
dissertation); the drawing code that several figures share lives here.
"""
