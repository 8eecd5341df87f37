"""``python -m checker`` is the ``bigactor`` command."""

from .cli import entry_point

entry_point()
