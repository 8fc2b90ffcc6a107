"""The Python examples run: the paper's controller evaluated through Python gives the batch's
outcomes run for run, and the trainer writes its summary and learning curve."""

import json
import os
import pathlib
import subprocess
import sys

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python"


def run(args, **kw):
    return subprocess.run([sys.executable, *map(str, args)], check=True, capture_output=True,
                          text=True, env=os.environ, **kw)


def test_python_evaluation_equals_the_batch(worlds, tmp_path):
    spec = worlds / "fields" / "avoidance_walls_paper.yaml"
    results = tmp_path / "walls.sqlite"
    subprocess.run([os.environ["SNOOKIE_CLI"], "-q", "batch", "run", str(spec), "--runs", "4",
                    "-o", str(results)], check=True)
    out = run([EXAMPLES / "evaluate_paper_controller.py", spec, "--runs", "4",
               "--compare", results]).stdout
    assert "4 runs" in out and "batch: 4 of these runs" in out, out
    assert "0 outcomes differ" in out, out


def test_the_trainer_runs_and_draws_its_curve(tmp_path):
    run([EXAMPLES / "train_cem.py", "--iterations", "2", "--population", "3", "--episodes", "1",
         "--episode-seconds", "2", "--test-walls", "1", "--out", tmp_path])
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert len(summary["curve"]) == 2 and len(summary["policy"]) == 9
    assert (tmp_path / "learning_curve.png").stat().st_size > 1000
