"""``python -m checker`` is the ``bigactor`` command::

$ python -m checker explore paper_examples/ex3_9_backchannel.bas --check progress,no-backchannel
"""

from checker.cli.main import entry_point

entry_point()
