"""The verification report: ``report.md`` (tables, figures, pass/fail), PNG figures, ``results.json``.

``results.json`` holds every experiment's result (checks, tables, figure
paths, notes and its numbers under ``data``) so that versions can be
compared; an experiment run again replaces its entry, the others stay.
Any entry of its ``experiments`` with the :class:`ExperimentResult` layout
is rendered, so other producers (the speed-accuracy studies) can add theirs.
Series longer than :data:`MAX_SERIES` values are stored at that many evenly
spaced indices (first and last kept).
"""

from __future__ import annotations

import datetime as _dt
import json
import os
import subprocess
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

import pycolloid
from pycolloid.verify.common import ExperimentResult, fmt, json_safe

MAX_SERIES = 1000
RESULTS = "results.json"
REPORT = "report.md"


def write(out_dir: str | os.PathLike[str], results: Sequence[ExperimentResult]) -> Path:
    """Merge ``results`` into ``out_dir/results.json`` and rewrite ``out_dir/report.md``; returns the report."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    store = load(out)
    stamp = _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds")
    commit = _git_commit()
    for r in results:
        entry = r.to_dict()
        entry["data"] = _compact(entry["data"])
        entry.update({"generated": stamp, "commit": commit, "pycolloid": pycolloid.__version__})
        store["experiments"][r.name] = entry
    store.update({"generated": stamp, "commit": commit, "pycolloid": pycolloid.__version__,
                  "series_note": f"series longer than {MAX_SERIES} values are stored at {MAX_SERIES} evenly spaced "
                                 "indices (first and last kept)"})
    _atomic(out / RESULTS, json.dumps(json_safe(store), indent=1, allow_nan=False) + "\n")
    path = out / REPORT
    _atomic(path, markdown(store))
    return path


def load(out_dir: str | os.PathLike[str]) -> dict[str, Any]:
    """The stored results of ``out_dir`` (an empty store when there are none or they are unreadable)."""
    path = Path(out_dir) / RESULTS
    try:
        store = json.loads(path.read_text(encoding="utf-8"))
        if isinstance(store, dict) and isinstance(store.get("experiments"), dict):
            return store
    except (OSError, ValueError):
        pass
    return {"experiments": {}}


def _atomic(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)


def _git_commit() -> str | None:
    try:
        out = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=Path(__file__).parent,
                             capture_output=True, text=True, timeout=10, check=False)
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() or None


def _compact(value: Any) -> Any:
    """Long numeric series thinned to MAX_SERIES values (same indices for equal lengths)."""
    if isinstance(value, dict):
        return {k: _compact(v) for k, v in value.items()}
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, (list, tuple)):
        if len(value) > MAX_SERIES and all(isinstance(v, (int, float, type(None))) for v in value):
            idx = np.unique(np.linspace(0, len(value) - 1, MAX_SERIES).round().astype(int))
            return [value[i] for i in idx]
        return [_compact(v) for v in value]
    return value


# --------------------------------------------------------------------------
# Markdown
# --------------------------------------------------------------------------

ORDER = ("wall_collision", "particle_collision", "drag", "capture", "microchannel", "deposition", "wall_hydrodynamics", "leveque", "studies")


def _cell(x: Any) -> str:
    text = fmt(x, 4) if not isinstance(x, str) else x
    return text.replace("|", "\\|").replace("\n", " ")


def _table(columns: Sequence[str], rows: Sequence[Sequence[Any]]) -> list[str]:
    lines = ["| " + " | ".join(_cell(c) for c in columns) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(_cell(v) for v in row) + " |" for row in rows]
    return lines


def _verdict(check: dict[str, Any]) -> str:
    if check["passed"]:
        return "pass"
    return "**FAIL**" if check.get("required", True) else "fail (known limitation, not required)"


def markdown(store: dict[str, Any]) -> str:
    """The report text for a results store (``results.json`` structure)."""
    exps = store["experiments"]
    names = [n for n in ORDER if n in exps] + sorted(n for n in exps if n not in ORDER)
    lines = [
        "# colloidalFoam verification report",
        "",
        (f"pycolloid {store.get('pycolloid', '?')}, commit {store.get('commit') or '?'}, "
         f"written {store.get('generated', '?')}. Produced by `pycolloid verify` (physics.md, Verification cases); "
         "every number is also in `results.json`."),
        "",
        "## Summary",
        "",
    ]
    rows = []
    for n in names:
        e = exps[n]
        checks = e.get("checks", [])
        n_ok = sum(c["passed"] for c in checks)
        rows.append([f"[{e['title']}](#{_anchor(e['title'])})", e.get("spec", ""), e.get("variant", ""),
                     "PASS" if e.get("passed") else "**FAIL**", f"{n_ok}/{len(checks)}",
                     f"{e.get('wall_time', 0):.0f}", e.get("commit") or ""])
    lines += _table(["experiment", "reproduces", "variant", "result", "checks passed", "wall time [s]", "commit"], rows)
    failing = [(exps[n]["title"], c) for n in names for c in exps[n].get("checks", []) if not c["passed"]]
    if failing:
        lines += ["", "### Failed checks", ""]
        lines += [f"- {title}: {c['name']}: measured {_cell(c['measured'])}, required {c['tolerance']} — "
                  f"{_verdict(c)}" + (f". {c['detail']}" if c.get("detail") else "") for title, c in failing]
    for n in names:
        lines += ["", *_section(exps[n])]
    return "\n".join(lines) + "\n"


def _anchor(title: str) -> str:
    keep = "".join(ch for ch in title.lower() if ch.isalnum() or ch in " -_")
    return keep.strip().replace(" ", "-")


def _section(e: dict[str, Any]) -> list[str]:
    checks = e.get("checks", [])
    n_ok = sum(c["passed"] for c in checks)
    lines = [
        f"## {e['title']}",
        "",
        (f"{e.get('spec', '')} · {e.get('variant', '')} variant · "
         f"**{'PASS' if e.get('passed') else 'FAIL'}** ({n_ok}/{len(checks)} checks) · "
         f"{e.get('wall_time', 0):.0f} s · {e.get('generated', '')}"),
    ]
    for note in e.get("notes", []):
        lines += ["", note]
    for t in e.get("tables", []):
        lines += ["", f"**{t['title']}**", "", *_table(t["columns"], t["rows"])]
        if t.get("note"):
            lines += ["", f"*{t['note']}*"]
    for f in e.get("figures", []):
        lines += ["", f"![{f['caption']}]({f['path']})", "", f"*{f['caption']}*"]
    if checks:
        lines += ["", "<details><summary>Checks</summary>", ""]
        lines += _table(["check", "measured", "tolerance", "result", "detail"],
                        [[c["name"], c["measured"], c["tolerance"], _verdict(c), c.get("detail", "")] for c in checks])
        lines += ["", "</details>"]
    return lines
