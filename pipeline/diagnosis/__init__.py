"""Diagnosis of missing physics (docs/diagnosis.md): locate where the
fitted base model and the recording differ, rank the physics library's
extensions by a score test, refit the best with the fit stage's engine, and
decide out of sample whether an extension is found, nothing is missing, or
the residual is unexplained.

One job per module: locate (windows, change points, spectrum, whiteness,
feature correlation), noise (from the recording), features (model state),
candidates (per-extension probe shapes, refit parameters, read-back), probe
(the score test), select (refit and held-out scoring, BIC), decide (the
verdict), finding (the words), figures (before/after), stage (the order).
"""
