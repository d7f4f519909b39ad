"""Regenerates the .pyi stubs of deck._deck from the installed module (run after a pip install).

    .venv/bin/python python/generate_stubs.py

pybind11-stubgen writes the stubs; the generic `__init__(self, *args, **kwargs)` of the plain
structs (classes with `_fields`) is then replaced by a typed signature naming every field,
which is what the runtime constructor accepts (by position in field order, or by keyword).
"""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
OUT = HERE / "deck" / "_deck"

CLASS_RE = re.compile(r"^class (\w+)(?:\(.*\))?:\n((?:(?:    .*)?\n)*)", re.M)
FIELDS_RE = re.compile(r"_fields: typing\.ClassVar\[tuple\] = \(([^)]*)\)")
PROP_RE = re.compile(r"@property\n\s+def (\w+)\(self\) -> (.+?):\n")
INIT = "def __init__(self, *args, **kwargs) -> None:"
# The structs' __setattr__ only improves the TypeError message; in a stub it would tell type
# checkers that any attribute may be set. It and the table it reads stay out of the stubs.
SETATTR_RE = re.compile(r"^    def __setattr__\(self, arg0: str, arg1: typing\.Any\) -> None:\n        \.\.\.\n",
                        re.M)
FIELD_TYPES_RE = re.compile(r"^    _field_types: typing\.ClassVar\[dict\] = .*\n", re.M)


def type_struct_inits(text: str) -> str:
    def fix(m: re.Match) -> str:
        block = m.group(0)
        f = FIELDS_RE.search(block)
        if not f or INIT not in block:
            return block
        names = re.findall(r"'(\w+)'", f.group(1))
        types = dict(PROP_RE.findall(block))
        args = ", ".join(f"{n}: {types.get(n, 'typing.Any')} = ..." for n in names)
        return block.replace(INIT, f"def __init__(self, {args}) -> None:")

    return CLASS_RE.sub(fix, text)


def main() -> int:
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([sys.executable, "-m", "pybind11_stubgen", "deck._deck", "-o", tmp,
                        "--exit-code"], check=True, cwd=tmp)
        src = Path(tmp) / "deck" / "_deck"
        if OUT.exists():
            shutil.rmtree(OUT)
        OUT.mkdir(parents=True)
        for pyi in sorted(src.glob("*.pyi")):
            # stubgen takes the bound class `Sequence` for typing.Sequence.
            text = pyi.read_text().replace("self: typing.Sequence", "self")
            text = type_struct_inits(text.replace("typing.Sequence", "Sequence"))
            text = FIELD_TYPES_RE.sub("", SETATTR_RE.sub("", text))
            (OUT / pyi.name).write_text(text)
            print(f"wrote {OUT / pyi.name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
