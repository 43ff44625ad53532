import os
import sys

# One BLAS thread, before numpy loads, unless the caller chose: a fit's last bits depend on the BLAS's
# thread count and an optimiser's path on those bits (OpenCap's two-feet refit: 6.71 % with one, 6.74 %
# with two), and Snakemake runs every job with one, so a command typed by hand gives the workflow's numbers.
for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

from pipeline.cli import main  # noqa: E402

sys.exit(main())
