"""The largest classes and functions of vc_traci/, in lines (docstrings and comments included):
where the code is getting too big to read. ``tests/test_layers.py`` holds the limits.

    python tools/code_sizes.py [--most N]
"""

from __future__ import annotations

import argparse
import ast
from pathlib import Path

PKG = Path(__file__).resolve().parents[1] / "vc_traci"


def sizes(kind: type) -> list[tuple[int, str]]:
    """(lines, "file:Name") of every ``kind`` (ast.ClassDef or ast.FunctionDef) in vc_traci/."""
    out = []
    for path in sorted(PKG.rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, kind):
                rel = path.relative_to(PKG.parent)
                out.append((node.end_lineno - node.lineno + 1, f"{rel}:{node.name}"))
    return sorted(out, reverse=True)


def file_sizes() -> list[tuple[int, str]]:
    return sorted(
        (
            (len(p.read_text(encoding="utf-8").splitlines()), str(p.relative_to(PKG.parent)))
            for p in PKG.rglob("*.py")
        ),
        reverse=True,
    )


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--most", type=int, default=8, help="rows per table")
    args = ap.parse_args(argv)
    for title, rows in (
        ("classes", sizes(ast.ClassDef)),
        ("functions", sizes(ast.FunctionDef)),
        ("files", file_sizes()),
    ):
        print(f"largest {title}:")
        for n, name in rows[: args.most]:
            print(f"  {n:5d}  {name}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
