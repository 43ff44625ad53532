"""Writers: data in, the text of a file format out (pure; the adapters put it on disk).

The counterpart of :mod:`pipeline.readers`, format by format:

=================  ==================================================================
module             writes
=================  ==================================================================
``trc``            OpenSim / Motion Analysis ``.trc`` markers (:func:`trc.trc_text`)
``mot``            OpenSim ``.mot`` / ``.sto`` tables: ground reaction forces in
                   ExternalLoads naming, model coordinates (:func:`mot.mot_text`)
``opensim_xml``    OpenSim 4 XML documents: a planar model (``.osim``) and the
                   ExternalLoads that apply a ``.mot`` to a body
``c3d``            C3D (an ezc3d object): markers, and force plates as TYPE 2 or 4
                   channels from a Recording and each plate's calibration
                   (:func:`c3d.c3d_object`, :class:`c3d.PlateCalibration`)
``qualisys``       Qualisys QTM TSV exports: the 3D marker export and one force
                   export per plate (:func:`qualisys.marker_export`,
                   :func:`qualisys.force_export`)
=================  ==================================================================

Each writer's output is read back by the matching reader in the tests
(tests/test_opensim_writers.py, tests/test_writers_lab.py,
tests/test_synthetic_writers.py) and by OpenSim itself (tests/test_opensim.py).
The synthetic generator writes its recordings through ``c3d`` and ``qualisys``
(via :mod:`pipeline.adapters.lab_files`); writers know nothing of the generator.
"""
