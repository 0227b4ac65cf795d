"""The package tree shows the layers, and imports only run downward:

    cli -> studies -> sumo (the SUMO adapter) | standalone -> config -> control -> errors

Checked on the source (every import statement, also inside functions), so it fails as soon as a
module of the control math imports SUMO or a lower layer imports a higher one.
"""

import ast
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "vc_traci"
SUMO_MODULES = {"libsumo", "traci", "sumolib", "sumo"}
# layer of every module (by its dotted name below vc_traci); higher numbers may import lower.
LAYERS = {
    "_version": 0,
    "errors": 0,
    "atomic": 1,
    "outputs": 1,
    "control": 1,
    "checks": 2,
    "config_schema": 2,  # the vc.toml schema: data the loader and the docs' reference share
    "config": 3,
    "scaffold": 3.5,  # config layer, above the loader it calls (init writes a vc.toml)
    "standalone": 4,
    "sumo": 4,
    "studies": 5,
    "cli": 6,
    "__main__": 7,
    "__init__": 7,
}


def _layer(module: str) -> int:
    return LAYERS[module.split(".")[0]]


def _module_or_package(package: str, name: str) -> str:
    candidate = f"{package}.{name}".strip(".")
    base = PKG.joinpath(*candidate.split("."))
    if base.with_suffix(".py").is_file() or base.is_dir():
        return candidate
    return package


def _imports(path: Path):
    """(absolute module names below vc_traci, third-party top-level names) imported by a file."""
    rel = path.relative_to(PKG).with_suffix("")
    package = list(rel.parts[:-1]) if rel.name != "__init__" else list(rel.parts[:-1])
    inner, outer = set(), set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                top = alias.name.split(".")[0]
                if top == "vc_traci":
                    inner.add(alias.name.split(".", 1)[1])
                else:
                    outer.add(top)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
                if node.module:
                    names = [target]
                else:  # from . import x: x is a module, or a name defined by the package
                    names = [_module_or_package(target, a.name) for a in node.names]
                inner.update(n or "__init__" for n in names)
            elif node.module and node.module.split(".")[0] == "vc_traci":
                inner.add(node.module.split(".", 1)[1] if "." in node.module else "__init__")
            elif node.module:
                outer.add(node.module.split(".")[0])
    return inner, outer


MODULES = sorted(p for p in PKG.rglob("*.py"))


def _name(path: Path) -> str:
    rel = path.relative_to(PKG).with_suffix("")
    return ".".join(rel.parts)


@pytest.mark.parametrize("path", MODULES, ids=_name)
def test_imports_only_run_downward(path):
    me = _name(path)
    inner, outer = _imports(path)
    for target in inner:
        if target.split(".")[0] == me.split(".")[0]:
            continue  # within one layer package
        assert _layer(target) < _layer(me) or me.split(".")[-1] == "__init__", (
            f"{me} (layer {_layer(me)}) imports {target} (layer {_layer(target)})"
        )
    if _layer(me) < LAYERS["standalone"] or me.startswith("standalone"):
        assert not (outer & SUMO_MODULES), f"{me} imports SUMO: {sorted(outer & SUMO_MODULES)}"


def test_only_the_sumo_adapter_talks_to_sumo():
    talkers = {
        _name(p) for p in MODULES if _imports(p)[1] & {"libsumo", "traci", "sumolib", "sumo"}
    }
    assert talkers and all(t.startswith("sumo.") for t in talkers), sorted(talkers)


def test_the_check_catches_a_control_module_importing_sumo(tmp_path, monkeypatch):
    """The check can fail: a control module with ``import libsumo`` inside a function."""
    fake = PKG / "control" / "_layer_probe.py"
    fake.write_text("def f():\n    import libsumo\n\n    return libsumo\n")
    try:
        with pytest.raises(AssertionError, match="imports SUMO"):
            test_imports_only_run_downward(fake)
    finally:
        fake.unlink()


def test_public_api_importable_as_documented():
    from vc_traci import VirtualCouplingListener, load_scenario, run_scenario
    from vc_traci.config import load_scenario as ls
    from vc_traci.sumo.plugin import VirtualCouplingListener as vcl
    from vc_traci.sumo.runner import run_scenario as rs

    assert (VirtualCouplingListener, load_scenario, run_scenario) == (vcl, ls, rs)


def test_no_class_outgrows_a_reader():
    """No class in vc_traci/ over 450 lines, and the step listener's module under 700: the
    listener is composed of parts (fleet, readings, coupling, paths, authority, stop plans)
    instead of growing with every network feature. ``python tools/code_sizes.py`` prints the
    sizes."""
    import importlib.util

    path = PKG.parent / "tools" / "code_sizes.py"
    spec = importlib.util.spec_from_file_location("code_sizes", path)
    sizes = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(sizes)
    largest, name = sizes.sizes(ast.ClassDef)[0]
    assert largest <= 450, f"{name}: {largest} lines"
    plugin = (PKG / "sumo" / "plugin.py").read_text(encoding="utf-8").splitlines()
    assert len(plugin) < 700
