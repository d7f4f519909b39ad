"""Executes the notebooks (nbclient) against the installed package."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

import deck

ROOT = Path(os.environ.get("DECK_REPO_ROOT", Path(__file__).resolve().parents[2]))
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
NEEDS_DATA = {"detect_mbzirc.ipynb"}


@pytest.mark.skipif(bool(os.environ.get("DECK_PY_SKIP_NOTEBOOKS")), reason="DECK_PY_SKIP_NOTEBOOKS")
@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_runs(path, tmp_path):
    import nbclient
    import nbformat

    if path.name in NEEDS_DATA and deck.datasets.find_dataset_dir() is None:
        if os.environ.get("CI"):
            pytest.fail("real frames not found (DECK_DATASET_DIR); required in CI")
        pytest.skip("real frames not found (set DECK_DATASET_DIR)")
    nb = nbformat.read(path, as_version=4)
    env_backend = os.environ.get("MPLBACKEND")
    os.environ["MPLBACKEND"] = "Agg"
    try:
        client = nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                                         resources={"metadata": {"path": str(path.parent)}})
        client.execute()
    finally:
        if env_backend is None:
            os.environ.pop("MPLBACKEND", None)
        else:
            os.environ["MPLBACKEND"] = env_backend
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
              if o.get("output_type") == "error"]
    assert not errors
