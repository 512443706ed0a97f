"""The library's error for invalid input, at the bottom of the layers so that every module can raise it,
the damping laws that the parameter files' schemas read included (:mod:`drillstring.config` re-exports it)."""

__all__ = ["ConfigError"]


class ConfigError(ValueError):
    """A parameter file (or a value derived from it) is invalid."""
