"""``python -m checker`` is the ``bigactor`` command."""

from checker.cli.main import entry_point

entry_point()
