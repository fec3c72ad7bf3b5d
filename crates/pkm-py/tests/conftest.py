"""Shared fixtures: the workspace root and the Rust reference values.

The reference values are computed through the Rust API by
``cargo run -p pkm-py --example reference_values`` (crates/pkm-py/examples). The committed
copy is ``tests/reference_values.json``; ``PKM_REFERENCE_VALUES`` names a freshly generated
file instead (CI generates one, so that the comparison is with the Rust code of the same
commit).
"""

import json
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]


def load_reference():
    """The reference values: ``PKM_REFERENCE_VALUES``, else the committed copy."""
    path = os.environ.get("PKM_REFERENCE_VALUES") or pathlib.Path(__file__).with_name(
        "reference_values.json"
    )
    with open(path) as f:
        return json.load(f)


@pytest.fixture(scope="session")
def reference():
    return load_reference()


@pytest.fixture(scope="session")
def root():
    return ROOT
