"""Shared paths of the Python tests; ctest sets them (tests/CMakeLists.txt)."""

import os
import pathlib

import pytest

WORLDS = pathlib.Path(os.environ.get("SNOOKIE_WORLDS_DIR", "worlds"))
TEST_DATA = pathlib.Path(os.environ.get("SNOOKIE_TEST_DATA_DIR", "tests/data"))


@pytest.fixture
def worlds():
    return WORLDS


@pytest.fixture
def test_data():
    return TEST_DATA
