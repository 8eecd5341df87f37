"""Fixtures shared by tests/ and paper_examples/: the thesis's city (Fig 2.3)."""

from __future__ import annotations

from pathlib import Path

import pytest

from semantics.model import Model, read_model

PAPER = Path(__file__).resolve().parent / "paper_examples"


def paper_model(name: str) -> Model:
    path = PAPER / name
    return read_model(path.read_text(encoding="utf-8"), str(path))


@pytest.fixture
def city_model() -> Model:
    return paper_model("fig2_3_city.bgm")


@pytest.fixture
def city(city_model):
    return city_model.agent
