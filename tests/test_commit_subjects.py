"""Commit subjects are at most 72 characters, with the detail in the body.

Held from 2026-12-22 05:00 UTC on (the commits before it keep theirs: the
project's records cite them by hash, so the history is not rewritten).
Reads the history this clone has, shallow or not."""

from __future__ import annotations

import shutil
import subprocess

import pytest

from conftest import ROOT

SINCE = "2026-12-22T05:00:00Z"
LIMIT = 72


def test_commit_subjects_are_at_most_72_characters():
    if shutil.which("git") is None or not (ROOT / ".git").exists():
        pytest.skip("not a git checkout")
    log = subprocess.run(["git", "log", f"--since={SINCE}", "--format=%h %s"], cwd=ROOT,
                         capture_output=True, text=True, check=True).stdout.splitlines()
    long = [line for line in log if len(line.split(" ", 1)[1]) > LIMIT]
    assert not long, f"commit subjects over {LIMIT} characters:\n" + "\n".join(long)
