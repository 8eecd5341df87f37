"""The spec language (``.bas``: "BigActor system") and the specs users write.

:func:`specs.language.load_spec` reads a spec file into a :class:`semantics.bigactors.system.System`.
"""
