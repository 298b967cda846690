"""Runs from the repository root (CTest's working folder), with PYTHONPATH=build/python."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(autouse=True)
def _in_root():
    os.chdir(ROOT)
