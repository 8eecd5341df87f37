"""The ``bigactor`` command: one module per group of sub-commands."""
