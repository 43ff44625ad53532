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
=================  ==================================================================

Each writer's output is read back by the matching reader in the tests
(tests/test_opensim_writers.py) and by OpenSim itself (tests/test_opensim.py).
The synthetic generator's C3D and Qualisys encoders are still in
:mod:`pipeline.synthetic` (``c3d``, ``qtm``).
"""
