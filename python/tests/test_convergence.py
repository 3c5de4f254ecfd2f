"""scripts/convergence.py on a tiny scene: its CSV shows path's RMSE falling with time."""
import csv
import json
import subprocess
import sys

from conftest import SOURCE_DIR, lit_box_document


def test_convergence_csv_shows_rmse_falling_for_path(tmp_path):
    scene = tmp_path / "box.json"
    scene.write_text(json.dumps(lit_box_document(size=16)))
    prefix = tmp_path / "box"
    subprocess.run([sys.executable, str(SOURCE_DIR / "scripts" / "convergence.py"), str(scene),
                    "-i", "path,photon", "--reference-spp", "1024", "--max-spp", "64",
                    "-o", str(prefix)], check=True)
    with open(f"{prefix}.csv") as f:
        rows = list(csv.DictReader(f))
    path = [r for r in rows if r["integrator"] == "path"]
    assert [int(r["spp"]) for r in path] == [1, 2, 4, 8, 16, 32, 64]
    errors = [float(r["rmse"]) for r in path]
    # 64 times the samples: the RMSE of an unbiased estimator falls 8-fold in expectation; ask
    # for 4-fold, and for a fall at each quadrupling of the samples.
    assert errors[-1] < errors[0] / 4
    assert all(errors[i + 2] < errors[i] for i in range(len(errors) - 2))
    assert all(float(r["seconds"]) > 0 and float(r["cpu_seconds"]) > 0 for r in rows)
    assert {r["integrator"] for r in rows} == {"path", "photon"}
    for ext in ["png", "svg"]:
        assert (tmp_path / f"box.{ext}").stat().st_size > 1000
