"""The PDF validation report: pure functions from loaded outputs to A4 pages.

:func:`subject_report` lays out ``reports/<subject>/validation.pdf`` (numbered
sections, one module each) and :func:`summary_report` ``reports/summary.pdf``.
Both return matplotlib figures, one a page; pipeline.adapters.report loads the
processed files into :mod:`pipeline.report.data` containers and writes the PDF.
"""
from __future__ import annotations

import matplotlib

from pipeline.report import (grf, inertia, kinematics, loads, missing, motion, provenance, quality,
                             sensitivity, softtissue)
from pipeline.report.data import RunInfo, SubjectData
from pipeline.report.layout import STYLE, Document

SECTIONS = (provenance, quality, inertia, kinematics, softtissue, grf, loads, sensitivity, motion)
TITLES = tuple(module.TITLE for module in SECTIONS) + (missing.TITLE,)

READING_GUIDE = (
    "This report validates a planar four-segment wobbling-mass model of this subject's drop landings against "
    "the subject's own recordings, following Pain & Challis (2006): most parameters are set a priori (inertia, "
    "touchdown state, heel pad), a few are fitted (torque generators, soft-tissue couplings). Sections 3 to 7 "
    "mirror the seed paper's Tables 1, 2, 4 and 5 and its Figure 2, with the seed's own numbers beside ours. "
    "Conventions: time zero is touchdown (first force sample above the contact threshold); forces in body "
    "weights (BW) are divided by the body mass used times g; segment angles are measured from the vertical, "
    "clockwise positive, as in the seed. Where an input is missing the section says so in a shaded box, and "
    "section 10 lists every such gap.")


def subject_report(subject: SubjectData, run: RunInfo, /) -> list:
    """Pages of one subject's validation report."""
    with matplotlib.rc_context(STYLE):
        doc = Document(header=f"Validation report: {subject.name}")
        doc.title(f"Validation report: {subject.name}",
                  "Drop landing, wobbling-mass model (after Pain & Challis 2006)")
        doc.paragraph(READING_GUIDE)
        doc.contents_room(len(TITLES) + 1)      # + Appendix A
        absent = []
        for module in SECTIONS:
            absent += module.add(doc, subject, run)
        missing.add(doc, subject, run, absent)
        provenance.appendix(doc, subject)
        return doc.finish()


def summary_report(subjects: list, run: RunInfo, /) -> list:
    """Pages of reports/summary.pdf: one table of subjects and the measured GRF overlay."""
    from pipeline.report import summary

    with matplotlib.rc_context(STYLE):
        doc = Document(header="Validation summary across subjects")
        summary.add(doc, subjects, run)
        return doc.finish(contents=False)
