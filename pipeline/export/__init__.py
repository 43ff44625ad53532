"""Exports of a subject's results to other tools' conventions (pure functions).

:mod:`pipeline.export.opensim`: the recorded landing, the subject's model and
its simulated landings as OpenSim reads them (docs/opensim.md).
"""
