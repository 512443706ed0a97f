"""The parameter files, shipped inside the package as ``drillstring.defaults``.

Not code: this file only makes ``config/`` importable as package data, so that
``importlib.resources.files("drillstring.defaults")`` finds ``model.yaml``, ``profiles/``,
``schema/`` and ``identification.yaml`` in an editable and in a regular install alike.
"""
