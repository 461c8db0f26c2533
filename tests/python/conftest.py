"""Shared fixtures: the source tree (shipped scenarios) and the trackcover CLI binary, which
several tests use as an independent path to the same numbers."""
import os
import pathlib

import pytest

import trackcover as tc

SOURCE = pathlib.Path(os.environ.get("TRACKCOVER_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))
BIN = os.environ.get("TRACKCOVER_BIN", str(SOURCE / "build" / "bin" / "trackcover"))


@pytest.fixture(scope="session")
def source():
    return SOURCE


@pytest.fixture(scope="session")
def cli():
    if not os.path.exists(BIN):
        pytest.skip("no trackcover binary at %s" % BIN)
    return BIN


@pytest.fixture(scope="session")
def fig5():
    return tc.load_scenario(str(SOURCE / "scenarios" / "paper_fig5.yaml"))
