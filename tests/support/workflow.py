"""Running the real Snakefile from tests."""
import hashlib
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
# The workflow tests check the wiring, not the fit's statistics (those: tests/test_fit*.py):
# fewer bootstrap replicates, Morris trajectories, rounds and evaluations keep the suite within its time.
REDUCED_FIT = {"bootstrap_replicates": 200, "morris_trajectories": 4, "max_rounds": 1, "max_evaluations": 12}
SNAKEMAKE = [sys.executable, "-m", "snakemake", "--snakefile", str(REPO / "Snakefile"), "--cores", "2"]


def tree_digest(folder):
    digest = hashlib.sha256()
    for path in sorted(Path(folder).rglob("*")):
        if path.is_file():
            digest.update(str(path.relative_to(folder)).encode() + path.read_bytes())
    return digest.hexdigest()


def snakemake(workdir, *extra):
    return subprocess.run([*SNAKEMAKE, "--directory", str(workdir), *extra], capture_output=True, text=True)
