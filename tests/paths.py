"""Where the real corpus is."""

from __future__ import annotations

import os
from pathlib import Path


def corpus_root() -> Path:
    """The real corpus: $BIGACTOR_CORPUS, else ``../shared/corpus`` beside the checkout,
    else the copy in ``tests/corpus`` (the same read-only files, kept so that a
    checkout without ``../shared`` still tests against them)."""
    if "BIGACTOR_CORPUS" in os.environ:
        return Path(os.environ["BIGACTOR_CORPUS"])
    here = Path(__file__).resolve().parent
    for parent in here.parents:
        candidate = parent / "shared" / "corpus"
        if candidate.is_dir():
            return candidate
    return here / "corpus"
