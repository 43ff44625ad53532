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
``c3d``            a Recording as an in-memory C3D (ezc3d object)
``qualisys``       Qualisys QTM TSV exports of a Recording
=================  ==================================================================

Each writer's output is read back by the matching reader in the tests, and the
OpenSim ones by OpenSim itself (tests/test_opensim.py).
"""
