import os
import pathlib
import shutil

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def qms_bin():
    """The `qms` command line: $QMS_BIN (the test command sets it), else one on PATH, else the
    workspace's debug or release build."""
    for candidate in [os.environ.get("QMS_BIN"), shutil.which("qms"),
                      ROOT / "target/debug/qms", ROOT / "target/release/qms"]:
        if candidate and pathlib.Path(candidate).exists():
            return str(candidate)
    pytest.fail("no qms binary: build it (cargo build) or set QMS_BIN")


@pytest.fixture(scope="session")
def root():
    return ROOT
