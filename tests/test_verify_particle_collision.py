"""The particle-collision experiment reports a case it cannot count collisions for; it does not crash.

The collision count comes from the solver's log (its running total, printed
every step).  A finished case whose log is gone -- copied results, a log
removed to save space -- is not run again under ``resume``, so the count is
unknown: the experiment must say so in a failed check and still judge what
the particles' own output shows (momentum and energy before and after).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from pycolloid.verify import particle_collision


@pytest.mark.solver
def test_a_case_without_its_log_is_a_failed_check_not_a_crash(solver: Path, tmp_path: Path) -> None:
    first = particle_collision.run(tmp_path)
    assert first.passed
    case_dir = tmp_path / "cases" / "quick" / "particle_collision" / "pcoll_headon"
    (case_dir / "log.colloidalFoam").unlink()

    again = particle_collision.run(tmp_path, resume=True)  # finished: not run again, so no new log

    assert not (case_dir / "log.colloidalFoam").exists()
    checks = {c.name: c for c in again.checks}
    collided = checks["head-on: collided, and separating afterwards"]
    assert not collided.passed and collided.measured is None
    # What the particles' output shows is judged as before
    for name in ("momentum conserved", "kinetic energy conserved", "velocities changed",
                 "no overlap beyond one step per collision"):
        assert checks[f"head-on: {name}"].passed, name
    assert again.data["pcoll_headon"]["collisions"] is None
    assert again.data["pcoll_headon"]["energy_after"] == first.data["pcoll_headon"]["energy_after"]
    # The other case keeps its log and passes every check
    assert all(c.passed for n, c in checks.items() if n.startswith("offset"))
