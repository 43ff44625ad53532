"""Synthetic subjects: lab-realistic recordings from clean model-frame signals.

- :mod:`pipeline.synthetic.lab`      model frame -> lab frame, clock, markers (noise, gaps), flight, standing
- :mod:`pipeline.synthetic.plate`    force-plate hardware and acquisition (amplifier, noise, drift, ADC)
- :mod:`pipeline.synthetic.realism`  the whole layer in one call (:func:`lab_recording`)

Files are encoded by :mod:`pipeline.writers.c3d` and :mod:`pipeline.writers.qualisys`
and written by :mod:`pipeline.adapters.lab_files`. Defaults and sources:
docs/synthetic.md.
"""
