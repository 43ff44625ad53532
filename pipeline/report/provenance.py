"""Section 1, provenance: input files with sha256, stage options, software, commit,
and where the subject model's values came from (measured / estimated / default)."""
from __future__ import annotations

from collections import Counter
from pathlib import PurePath

from pipeline.report import fmt
from pipeline.report.data import RunInfo, SubjectData

TITLE = "Provenance"
KINDS = ("measured", "estimated", "default")

APPENDIX_TITLE = "Every model value with its provenance"


def _relative(path, folder: str) -> str:
    text = str(path or "")
    return text[len(folder) + 1:] if folder and text.startswith(folder + "/") else text


def input_files(subject: SubjectData) -> list:
    """(trial, role, what, file, sha256) for subject.yaml and every recording the ingest stage read;
    files inside the subject's raw folder are named relative to it."""
    folder = str(PurePath(subject.subject_file).parent)
    rows = [("-", "-", "subject description", _relative(subject.subject_file, folder), subject.subject_sha256)]
    for trial in subject.trials.values():
        if trial.markers_meta:
            source = trial.markers_meta.get("provenance", {})
            what = "video" if source.get("format") == "video" else "markers"
            rows.append((trial.name, trial.role, what, _relative(source.get("path"), folder), source.get("sha256")))
        if trial.forces_meta:
            listed = trial.forces_meta.get("files") or [trial.forces_meta.get("provenance", {})]
            for entry in listed:
                rows.append((trial.name, trial.role, "forces", _relative(entry.get("path"), folder),
                             entry.get("sha256")))
    return rows


def flatten(mapping: dict, prefix: str = "") -> list:
    """Nested options to (dotted.key, value) rows, in key order."""
    rows = []
    for key in sorted(mapping):
        value = mapping[key]
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            rows += flatten(value, f"{name}.")
        else:
            rows.append((name, ", ".join(map(str, value)) if isinstance(value, (list, tuple)) else str(value)))
    return rows


def provenance_entries(document) -> list:
    """model/provenance.json as a list of entries with an ``address``, whatever its nesting:
    {address: entry}, {"parameters": {...} or [...]}, or a list of entries."""
    if isinstance(document, dict) and "parameters" in document and len(document) <= 3:
        document = document["parameters"]
    if isinstance(document, dict):
        return [{"address": address, **entry} for address, entry in document.items() if isinstance(entry, dict)]
    return [entry for entry in (document or []) if isinstance(entry, dict)]


def _kind(entry) -> str:
    kind = str(entry.get("kind", "unknown"))
    return next((k for k in KINDS if kind.startswith(k)), kind)


def _source(entry) -> str:
    parts = [entry.get("source"), entry.get("file"), entry.get("key")]
    where = entry.get("from")
    if isinstance(where, dict):
        parts += [where.get("file"), where.get("key")]
    elif where:
        parts.append(str(where))
    return "; ".join(str(p) for p in parts if p)


def add(doc, subject: SubjectData, run: RunInfo) -> list:
    absent = []
    doc.section(1, TITLE)
    sentences = [f"Subject {subject.name}.", subject.document.get("description", "").strip().rstrip(".") + ".",
                 f"Source: {subject.document.get('source', 'not given in subject.yaml')}."]
    drop = subject.document.get("drop_height_m")
    if drop is not None:
        sentences.append(f"Drop height {fmt.num(drop, 2)} m.")
    doc.paragraph(" ".join(s for s in sentences if s != "."))
    folder = PurePath(subject.subject_file).parent
    doc.table(["trial", "role", "file holds", "file", "sha256"], input_files(subject), size_pt=6.3,
              title="Input files", note=f"Files in {folder}/. sha256 of each file as read by the ingest stage "
              "(subject.yaml: as read by the report); a changed file changes its digest.")
    if not subject.trials:
        absent.append("recordings: subject.yaml lists no trials")
        doc.notice("subject.yaml lists no trials, so there are no recordings to process: only the stages "
                   "that need anthropometry ran for this subject.")
    software = [(name, version) for name, version in run.software.items()]
    doc.table(["software", "version"], software + [("pipeline code (git commit)", run.git_commit)],
              title="Software", size_pt=7.0)
    # a mapping option (fit.fit_trial) is flattened to one row a key, each with the option's source
    rows = [(name, value, run.option_sources.get(name, run.option_sources.get(name.rsplit(".", 1)[0], "")))
            for name, value in flatten(run.config)]
    doc.table(["stage option (unit in its name)", "value", "from"], rows, size_pt=6.5,
              title="Configuration (config/config.yaml with its defaults filled in, and this subject's "
                    "subject.yaml options: over it)")
    doc.heading("Subject model: where each value comes from")
    if subject.model_provenance is None:
        absent.append("subject-model provenance (model/provenance.json): the subject-model stage has not run")
        doc.notice("the subject-model stage has not run for this subject (processed/"
                   f"{subject.name}/model/provenance.json absent), so the count of measured, estimated "
                   "and default model values cannot be given.")
        return absent
    entries = provenance_entries(subject.model_provenance)
    counts = Counter(_kind(e) for e in entries)
    summary = ", ".join(f"{counts.get(k, 0)} {k}" for k in KINDS)
    others = sorted(k for k in counts if k not in KINDS)
    doc.paragraph(f"{len(entries)} model values: {summary}"
                  + (", " + ", ".join(f"{counts[k]} {k}" for k in others) if others else "")
                  + f". Every value with its source is listed in Appendix A ({APPENDIX_TITLE}).")
    return absent


def appendix(doc, subject: SubjectData) -> None:
    """Appendix A: every model value with its provenance (pages long, so after the
    sections a reviewer reads first)."""
    if subject.model_provenance is None:
        return
    doc.section("A", APPENDIX_TITLE)
    rows = [(e["address"], fmt.sig(e.get("value"), 4) if not isinstance(e.get("value"), str) else e["value"],
             e.get("unit", ""), _kind(e), _source(e)) for e in provenance_entries(subject.model_provenance)]
    doc.table(["address", "value", "unit", "kind", "source (file, key)"], rows, size_pt=6.3)
