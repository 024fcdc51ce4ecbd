"""The main job shows its progress and says what it found:
``dsmcparcel run`` shows the simulated time against the end time and the
time left (one updating line on a terminal, a line every few seconds in a
log), and each case's Allrun ends with ``dsmcparcel summary``: a few lines
whose numbers are report.json's, the same lines report.md opens with."""

from __future__ import annotations

import io
import json
import os
import pty
import re
import subprocess
import sys
from pathlib import Path

import pytest

from _synthetic import write_cluster_case
from conftest import foam_dictionary
from dsmcparcel.cli import main
from dsmcparcel.openfoam import foam_env
from dsmcparcel.report import REPORT_DIR
from dsmcparcel.solverrun import LOG_NAME, ProgressDisplay, format_duration, read_solver_log


class Clock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def test_progress_in_a_log_is_a_line_every_interval_with_the_time_left():
    clock, out = Clock(), io.StringIO()
    display = ProgressDisplay(out, 1.0, interval=5.0, terminal=False, clock=clock)
    display.update(None)
    assert out.getvalue() == ""  # nothing before the first step
    display.update(0.1)  # the first step: shown at once, no pace yet
    for second in range(1, 13):
        clock.now = 100.0 + second
        display.update(0.1 + 0.05 * second)  # 0.05 s of simulated time a second
    lines = out.getvalue().splitlines()
    assert len(lines) == 3  # at 0 s, 5 s and 10 s
    assert lines[0] == "dsmcParcelFoam: t = 0.1 of 1 s (10 %), 0 s so far, estimating the time left"
    # at 10 s: t = 0.6, 0.4 s to go at 0.05 s a second
    assert lines[2] == "dsmcParcelFoam: t = 0.6 of 1 s (60 %), 10 s so far, about 8 s left"
    display.finish("dsmcParcelFoam: done")
    assert out.getvalue().endswith("about 8 s left\ndsmcParcelFoam: done\n")


def test_the_time_left_follows_the_recent_pace():
    """The riser slows as its clusters form: the estimate uses the last
    quarter of the run so far (at least the window), not its whole."""
    clock, out = Clock(), io.StringIO()
    display = ProgressDisplay(out, 1.0, interval=1e9, window=30.0, terminal=False, clock=clock)
    simulated = 0.0
    for second in range(201):
        clock.now = 100.0 + second
        display.update(simulated)
        simulated += 0.004 if second < 100 else 0.001  # the pace falls to a quarter at 100 s
    # at 200 s: t = 0.5, the last 50 s at 0.001 s a second: 500 s left (at the mean pace, 200 s)
    assert display.left(clock.now) == pytest.approx(500.0)


def test_progress_on_a_terminal_is_one_line_rewritten_in_place():
    clock, out = Clock(), io.StringIO()
    display = ProgressDisplay(out, 2.0, interval=5.0, terminal=True, clock=clock)
    for second in range(4):
        clock.now = 100.0 + second
        display.update(0.5 * second)
    display.finish("dsmcParcelFoam: t = 2 of 2 s, done in 4 s")
    text = out.getvalue()
    assert text.count("\n") == 1 and text.endswith("\n")  # one line, ended when the run ends
    shown = [part.rstrip() for part in text.split("\r") if part]
    assert shown[1] == "dsmcParcelFoam: t = 0.5 of 2 s (25 %), 1 s so far, about 3 s left"
    assert shown[-1] == "dsmcParcelFoam: t = 2 of 2 s, done in 4 s"


def test_durations_read_as_a_person_reads_them():
    assert [format_duration(s) for s in (0.4, 42, 221, 3900)] == ["0 s", "42 s", "3 min 41 s", "1 h 05 min"]


def _session(steps: list[float], closing: str) -> str:
    banner = "Build  : OPENFOAM=1912\nExec   : dsmcParcelFoam\nTime   : 01:33:17\n"
    body = "".join(f"Time = {t}\n\nExecutionTime = 0.5 s  ClockTime = {i + 1} s\n\n" for i, t in enumerate(steps))
    return banner + "Create time\n" + body + closing


def test_solver_log_sums_the_wall_time_of_its_sessions(tmp_path):
    """A log appended to by three starts: one that ended (its own closing
    wall time), one killed (its last ClockTime), one at the end already."""
    log = tmp_path / LOG_NAME
    log.write_text(_session([0.1, 0.2], "dsmcParcelFoam: wall time 2.5 s, of which cloud 1 s\nEnd\n")
                   + _session([0.3, 0.4, 0.5], "")
                   + _session([], "dsmcParcelFoam: time 0.5 has reached endTime 0.5: the run is finished, "
                                  "nothing to do\n"))
    found = read_solver_log(log)
    assert (found.sessions, found.wall_time, found.last_time, found.finished_already) == (2, 5.5, 0.5, True)
    assert read_solver_log(tmp_path / "none") is None


# ----- the summary -----------------------------------------------------------------


def _same(shown: str, value: float, scale: float = 1.0) -> None:
    """A summary number is report.json's at the summary's three digits."""
    assert float(shown) == float(f"{value * scale:.3g}"), (shown, value)


def check_summary(lines: list[str], document: dict, folder: Path) -> None:
    """Every number of the summary ``lines`` against report.json's ``document``."""
    summary, rows, run = document["summary"], document["times"], document["run"]
    first, last = rows[0], rows[-1]
    head = re.fullmatch(rf"{re.escape(document['label'])}: (\d)D, (\d+) x (\d+) cells, t = (\S+) to (\S+) s "
                        r"simulated(?: in (.+?) of solver wall time(?: \((\d+) starts\))?|, the solver's wall time "
                        r"unknown \(no log.dsmcParcelFoam with time steps\))\.", lines[0])
    assert head, lines[0]
    assert int(head[1]) == document["dimensions"] and (int(head[2]), int(head[3])) == (
        document["grid"]["ny"], document["grid"]["nz"])
    _same(head[4], run["start_time"])
    _same(head[5], run["end_time"])
    if run["solver_wall_time"] is None:
        assert head[6] is None
    else:
        assert head[6] == format_duration(run["solver_wall_time"])
        assert int(head[7] or 1) == run["solver_sessions"]
    clusters = re.fullmatch(r"Clusters per time: (\S+) \(V (\S+), inverse V (\S+)\), the mean over (\d+) times from "
                            r"(\S+) to (\S+) s; at t = (\S+) s (\d+) \(V (\d+), inverse V (\d+)\)\.", lines[1])
    assert clusters, lines[1]
    for shown, key in zip(clusters.groups()[:3], ("mean_n_clusters", "mean_n_V", "mean_n_inverse_V"), strict=True):
        _same(shown, summary[key])
    assert int(clusters[4]) == len(rows) == summary["n_times"]
    _same(clusters[5], first["time"])
    _same(clusters[6], last["time"])
    _same(clusters[7], last["time"])
    assert tuple(map(int, clusters.groups()[7:])) == (last["n_clusters"], last["n_V"], last["n_inverse_V"])
    if summary["n_V_total"]:
        sizes = re.fullmatch(r"Median d_cl of the V clusters: (\S+) mm \((\d+) V clusters, (\S+) to (\S+) mm\)\.",
                             lines[2])
        assert sizes, lines[2]
        _same(sizes[1], summary["d_cl_median"], 1e3)
        assert int(sizes[2]) == summary["n_V_total"]
        _same(sizes[3], summary["d_cl_min"], 1e3)
        _same(sizes[4], summary["d_cl_max"], 1e3)
    else:
        assert lines[2] == "Median d_cl of the V clusters: none found."
    slip = re.fullmatch(r"Slip velocity: (\S+) m/s \(particles relative to the gas, the mean over the second half "
                        r"of the times\)\.", lines[3])
    assert slip, lines[3]
    _same(slip[1], summary["slip_velocity_second_half_mean"])
    variance = re.fullmatch(r"Solid-fraction variance: (\S+) times its random value at t = (\S+) s \(the normalised "
                            r"variance, 1 for randomly placed particles; (\S+) at t = (\S+) s, at most (\S+)\)\.",
                            lines[4])
    assert variance, lines[4]
    _same(variance[1], summary["normalised_variance_final"])
    _same(variance[2], last["time"])
    _same(variance[3], first["normalised_variance"])
    _same(variance[4], first["time"])
    _same(variance[5], summary["normalised_variance_max"])
    assert lines[5:] == [f"Report: {folder / 'report.md'}",
                         f"Fig. 2 (solid fraction maps): {folder / 'fig2_solid_fraction.png'}"]
    # report.md opens with the same lines
    markdown = (folder / "report.md").read_text().splitlines()
    assert markdown[0].startswith("# Cluster report") and markdown[1] == ""
    assert [line.rstrip() for line in markdown[2:7]] == lines[:5]


def test_summary_numbers_are_the_reports(tmp_path, capsys):
    """On planted clusters (V ones among them) and a solver log of two starts."""
    case = write_cluster_case(tmp_path / "planted")
    (case / LOG_NAME).write_text(_session([0.1, 0.2], "dsmcParcelFoam: wall time 61 s, of which cloud 1 s\n")
                                 + _session([0.3], "dsmcParcelFoam: wall time 20 s, of which cloud 1 s\n"))
    assert main(["report", str(case), "--no-progress"]) == 0
    capsys.readouterr()
    assert main(["summary", str(case)]) == 0
    lines = capsys.readouterr().out.splitlines()
    folder = case / REPORT_DIR
    document = json.loads((folder / "report.json").read_text())
    assert document["summary"]["n_V_total"] > 0 and document["run"]["solver_sessions"] == 2
    assert "in 1 min 21 s of solver wall time (2 starts)" in lines[0]
    check_summary(lines, document, folder)


def test_summary_without_a_report_says_so(tmp_path, capsys):
    assert main(["summary", str(tmp_path)]) == 1
    err = capsys.readouterr().err.strip()
    assert err == f"dsmcparcel: error: {tmp_path / REPORT_DIR / 'report.json'}: no report: run dsmcparcel report first"


# ----- on a real run ---------------------------------------------------------------


def _on_a_terminal(command: list[str]) -> tuple[int, str]:
    """Run ``command`` with its output on a pseudo-terminal; its exit code and output."""
    leader, follower = pty.openpty()
    process = subprocess.Popen(command, stdout=follower, stderr=follower, stdin=subprocess.DEVNULL, env=foam_env())
    os.close(follower)
    chunks = []
    while True:
        try:
            chunk = os.read(leader, 4096)
        except OSError:  # the terminal's other end closed
            break
        if not chunk:
            break
        chunks.append(chunk)
    os.close(leader)
    return process.wait(timeout=600), b"".join(chunks).decode(errors="replace")


def test_allrun_shows_the_progress_and_ends_with_the_summary(tmp_path):
    """The tutorial shortened (`dsmcparcel case tutorial --end-time 0.05`)
    through its Allrun with the output in a log: the solver's log still in
    log.dsmcParcelFoam, progress lines, then the summary with report.json's
    numbers.  Extended and continued by `dsmcparcel run` on a terminal: one
    line rewritten in place, and the summary counts both starts."""
    case = tmp_path / "short"
    assert main(["case", "tutorial", str(case), "--end-time", "0.05", "--write-interval", "0.01",
                 "--parcels", "4000", "--dictionaries-only"]) == 0
    result = subprocess.run([str(case / "Allrun")], capture_output=True, text=True, timeout=900, env=foam_env())
    assert result.returncode == 0, result.stdout + result.stderr
    out = result.stdout.splitlines()
    assert "\r" not in result.stdout
    assert f"Running dsmcParcelFoam on {case}, its log in log.dsmcParcelFoam" in out
    progress = [line for line in out if re.fullmatch(r"dsmcParcelFoam: t = \S+ of 0.05 s \(\d+ %\), .* so far, "
                                                     r"(about .* left|estimating the time left)", line)]
    assert progress, result.stdout
    assert any(re.fullmatch(r"dsmcParcelFoam: t = 0.05 of 0.05 s, done in .+", line) for line in out)
    log = (case / LOG_NAME).read_text()
    assert "Time = " in log and log.rstrip().endswith("End") and "dsmcParcelFoam: t =" not in log
    start = next(i for i, line in enumerate(out) if line.startswith("short: 2D, 40 x 40 cells"))
    folder = case / REPORT_DIR
    document = json.loads((folder / "report.json").read_text())
    assert document["run"]["end_time"] == pytest.approx(0.05) and document["run"]["solver_sessions"] == 1
    check_summary(out[start:start + 7], document, folder)

    foam_dictionary(case / "system" / "controlDict", "-entry", "endTime", "-set", "0.07")
    code, shown = _on_a_terminal([sys.executable, "-m", "dsmcparcel.cli", "run", str(case)])
    assert code == 0, shown
    lines = shown.replace("\r\n", "\n").split("\n")
    assert lines[0] == f"Running dsmcParcelFoam on {case}, its log in log.dsmcParcelFoam"
    assert re.fullmatch(r"(\r?dsmcParcelFoam: t = [^\r]*)+ *\rdsmcParcelFoam: t = 0.07 of 0.07 s, done in .+",
                        lines[1]), repr(lines[1])
    assert lines[2:] == [""]
    assert main(["report", str(case), "--no-progress"]) == 0
    assert read_solver_log(case / LOG_NAME).sessions == 2
    document = json.loads((folder / "report.json").read_text())
    assert document["run"]["solver_sessions"] == 2 and document["run"]["end_time"] == pytest.approx(0.07)

    # at its end already: said, and the exit code 0
    again = subprocess.run([sys.executable, "-m", "dsmcparcel.cli", "run", str(case)], capture_output=True,
                           text=True, timeout=600, env=foam_env())
    assert again.returncode == 0
    assert again.stdout.splitlines()[-1] == ("dsmcParcelFoam: the run had reached its end time 0.07 s already, "
                                             "nothing to do")
