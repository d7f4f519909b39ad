"""The `deck` console script: installed, lists its subcommands, exit codes of deckbench."""

from __future__ import annotations

import shutil
import subprocess
import sys

import pytest

from deck import cli
from deck.cli._common import CliError, Exit, require


def test_console_script_is_installed_and_prints_help():
    exe = shutil.which("deck") or str(__import__("pathlib").Path(sys.executable).parent / "deck")
    r = subprocess.run([exe, "--help"], capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    assert "usage: deck" in r.stdout


def test_no_command_is_a_usage_error(capsys):
    assert cli.main([]) == Exit.USAGE
    assert "usage: deck" in capsys.readouterr().err


def test_require_names_the_missing_package_and_the_extra():
    with pytest.raises(CliError) as e:
        require("surely_not_a_module_xyz", "plot")
    assert "surely_not_a_module_xyz" in str(e.value)
    assert "deck[plot]" in str(e.value)
    assert e.value.code == Exit.USAGE
