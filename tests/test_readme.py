"""The README and the documents it links: every ``](path)`` link resolves to a
file or folder git tracks, the README stays a user document (at most 420
lines, no seed numbers), and each committed study result that has a
findings.md links it near its top, as the study's writer does."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
sys.path.insert(0, str(ROOT / "studies"))

#: The line each study's README writer puts under its title when findings.md exists.
FINDINGS_LINE = "What these results show, in words: [findings.md](findings.md)."
#: Documents whose links are checked: the README and those written beside it.
DOCUMENTS = [README, ROOT / "tests" / "README.md", ROOT / "bench" / "README.md", ROOT / "bench" / "HISTORY.md",
             *sorted((ROOT / "studies" / "results").glob("*/findings.md"))]
LINK = re.compile(r"\]\(([^)\s]+)\)")


def _tracked() -> set[str] | None:
    """Every path git tracks, and every folder above one; None outside a git checkout."""
    try:
        out = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    paths: set[str] = set()
    for name in out.decode().split("\0"):
        if not name:
            continue
        parts = name.split("/")
        paths.update("/".join(parts[:k]) for k in range(1, len(parts) + 1))
    return paths


def links(document: Path) -> list[str]:
    """The local targets of a Markdown document's ``](target)`` links, anchors cut off."""
    targets = []
    text = re.sub(r"`[^`\n]*`", "", document.read_text())  # code spans are not links
    for target in LINK.findall(text):
        if re.match(r"[a-z]+:", target) or target.startswith("#"):
            continue
        targets.append(target.split("#", 1)[0])
    return targets


@pytest.mark.parametrize("document", DOCUMENTS, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_link_resolves(document):
    tracked = _tracked()
    missing = []
    for target in links(document):
        path = (document.parent / target).resolve()
        if not path.exists():
            missing.append(target)
            continue
        relative = path.relative_to(ROOT).as_posix() if path != ROOT else ""
        if tracked is not None and relative and relative not in tracked:
            missing.append(f"{target} (not tracked by git)")
    assert not missing, f"{document.relative_to(ROOT)}: links that do not resolve: {missing}"


def test_readme_links_each_study_and_the_records():
    targets = set(links(README))
    for study in ("riser_resolution", "cluster_campaign", "cluster_campaign_before_fixes", "dimension_study",
                  "cluster_size"):
        assert f"studies/results/{study}/README.md" in targets
        assert f"studies/results/{study}/findings.md" in targets
    for target in ("studies/results/stability_map/findings.md", "studies/results/soak/findings.md",
                   "studies/results/verification/findings.md", "tests/README.md", "bench/README.md",
                   "bench/HISTORY.md", "bench/records/", "doc/tutorial_fig2.png", "cases/README.md"):
        assert target in targets, target


def test_readme_is_a_user_document():
    text = README.read_text()
    assert len(text.splitlines()) <= 420
    assert not re.search(r"seed 00", text, re.IGNORECASE)
    assert not re.search(r"\bsessions?\b", text, re.IGNORECASE)
    assert not re.search(r"\bissue \d", text, re.IGNORECASE)


def test_committed_study_results_link_their_findings():
    results = ROOT / "studies" / "results"
    written = {"soak": "soak.md", "stability_map": "stability_map.md"}
    checked = 0
    for findings in sorted(results.glob("*/findings.md")):
        page = findings.parent / written.get(findings.parent.name, "README.md")
        if not page.is_file():  # a study whose results are still to be written
            continue
        top = page.read_text().splitlines()[:6]
        assert FINDINGS_LINE in top, f"{page.relative_to(ROOT)} does not link findings.md near its top"
        checked += 1
    assert checked >= 6


def test_the_map_and_the_soak_writers_link_findings():
    from soak_run_study.soak import markdown as soak_markdown
    from stability_map_study.corners import markdown as map_markdown

    assert FINDINGS_LINE in map_markdown([], "0" * 40, True).splitlines()[:4]
    assert FINDINGS_LINE not in map_markdown([], "0" * 40)
    record = json.loads((ROOT / "studies" / "results" / "soak" / "soak.json").read_text())
    assert FINDINGS_LINE in soak_markdown(record, "soak.png", True).splitlines()[:4]
    assert FINDINGS_LINE not in soak_markdown(record, "soak.png")
