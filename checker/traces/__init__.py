"""Traces (TRACE_FORMAT.md): writing them, reading them, checking them against the
semantics, and the original runtime's state logs."""
