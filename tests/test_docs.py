"""The front page and the docs stay true to the code: generated references equal to the code,
links and anchors that resolve, every docs page in the site's navigation, the README's two
commands the ones CI runs, LICENSE and CITATION.cff agreeing with pyproject, and the Python
examples running from a directory that is not the repository."""

import importlib.util
import re
import subprocess
import sys

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib
from pathlib import Path

import pytest

from vc_traci.cli import build_parser

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
PAGES = sorted(DOCS.glob("*.md"))
MARKDOWN = [ROOT / "README.md", ROOT / "CONTRIBUTING.md", ROOT / "CHANGELOG.md", *PAGES]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
PAPER_TITLE = "Virtual Coupling Train Following Control Using High Order Control Barrier Functions"


def update_docs():
    spec = importlib.util.spec_from_file_location("update_docs", ROOT / "tools" / "update_docs.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_generated_references_are_current():
    assert update_docs().stale() == [], "run `python tools/update_docs.py`"


def test_the_cli_reference_is_every_command_and_option():
    text = (DOCS / "cli.md").read_text(encoding="utf-8")
    sub = next(a for a in build_parser()._actions if a.dest == "command")
    for name, parser in sub.choices.items():
        assert f"### `{name}`" in text, name
        for action in parser._actions:
            assert action.help, f"{name} {action.dest}: no help text"
            for option in action.option_strings:
                if option not in ("-h", "--help"):
                    assert f"`{option}" in text or f", {option}" in text, (name, option)


def test_readme_is_a_front_page_with_the_two_commands_ci_runs():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert len(text.splitlines()) <= 300
    first = re.search(r"```bash\n(.*?)```", text, re.S).group(1).splitlines()
    assert first[0].endswith("pip install . && python -m vc_traci run sumo_scenarios/metro_line")
    assert first[1].endswith("pip install '.[test,dask]' && python -m pytest")
    assert text.index("```bash") < 40  # the first lines, before anything else
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert "pip install --quiet '.[test,dask]'" in ci and "\npython -m pytest\n" in ci
    sub = next(a for a in build_parser()._actions if a.dest == "command")
    for name in sub.choices:  # every command in the README's table
        assert re.search(rf"^\| `[^|]*\b{re.escape(name)}\b", text, re.M), name


def slug(heading: str) -> str:
    """GitHub's (and mkdocs') anchor of a markdown heading."""
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return text.replace(" ", "-")


def anchors(path: Path) -> set[str]:
    text = re.sub(r"```.*?```", "", path.read_text(encoding="utf-8"), flags=re.S)
    seen, out = {}, set()
    for heading in re.findall(r"^#{1,6} (.+)$", text, re.M):
        base = slug(heading)
        n = seen.get(base, 0)
        seen[base] = n + 1
        out.add(base if n == 0 else f"{base}-{n}")
    return out


@pytest.mark.parametrize("page", MARKDOWN, ids=lambda p: str(p.relative_to(ROOT)))
def test_relative_links_and_anchors_resolve(page):
    text = re.sub(r"```.*?```", "", page.read_text(encoding="utf-8"), flags=re.S)
    for target in re.findall(r"\]\(([^)\s]+)\)", text):
        if re.match(r"[a-z]+:", target):  # https:, mailto:
            continue
        file, _, anchor = target.partition("#")
        dest = (page.parent / file).resolve() if file else page
        assert dest.exists(), f"{page.name}: link to {target}: no such file"
        if anchor:
            assert anchor in anchors(dest), f"{page.name}: link to {target}: no such anchor"


def test_every_docs_page_is_in_the_site_navigation():
    nav = re.findall(r":\s*(\S+\.md)\s*$", (ROOT / "mkdocs.yml").read_text(), re.M)
    assert sorted(nav) == sorted(p.name for p in PAGES)


def test_license_and_citation_agree_with_pyproject():
    license_text = (ROOT / "LICENSE").read_text(encoding="utf-8")
    assert PYPROJECT["license"] == "MIT" and license_text.startswith("MIT License")
    assert "LICENSE" in PYPROJECT["license-files"]
    cff = (ROOT / "CITATION.cff").read_text(encoding="utf-8")

    def field(name: str) -> str:
        return re.search(rf"^{name}: \"?([^\"\n]+)\"?$", cff, re.M).group(1)

    assert field("cff-version") == "1.2.0" and field("type") == "software"
    assert field("version") == PYPROJECT["version"]
    assert field("license") == PYPROJECT["license"]
    assert field("title").startswith(f"{PYPROJECT['name']}: ")
    assert re.search(rf"^    title: \"{PAPER_TITLE}\"$", cff, re.M), "the method paper"
    assert PAPER_TITLE in (ROOT / "README.md").read_text(encoding="utf-8").replace("\n", " ")


def python_examples() -> list[tuple[str, str]]:
    out = []
    for page in (ROOT / "README.md", DOCS / "api.md"):
        for i, code in enumerate(re.findall(r"```python\n(.*?)```", page.read_text(), re.S)):
            if "run_scenario(" in code or "addStepListener(" in code or "read_table(" in code:
                out.append((f"{page.name}[{i}]", code))
    return out


@pytest.mark.parametrize(
    "code", [c for _, c in python_examples()], ids=[n for n, _ in python_examples()]
)
def test_python_examples_run_from_any_directory(code, tmp_path):
    proc = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path, timeout=600
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
