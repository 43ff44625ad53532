"""A PDF outline (the bookmarks a reader's side panel lists), added to a finished PDF.

Matplotlib's PDF backend writes no outline, so the report's PDF gets one afterwards as
an incremental update (PDF 32000-1:2008, 7.5.6): the original bytes stay as they are,
and appended to them are the outline objects, a new document catalog under the old
catalog's object number (pointing to the outline and asking viewers to show it), a
cross-reference section for those objects and a trailer whose /Prev points back to
the original one. Bytes in, bytes out, the same bytes for the same input.

It reads what matplotlib writes: a classic cross-reference table, a catalog
``<< /Type /Catalog /Pages n 0 R >>`` and one page tree whose /Kids list the pages
in order. A PDF of another shape is refused with a ValueError rather than guessed at.
"""
from __future__ import annotations

import re

_STARTXREF = re.compile(rb"startxref\s+(\d+)\s+%%EOF\s*$")
_TRAILER = re.compile(rb"trailer\s*<<(.*?)>>\s*startxref", re.S)


def _object(pdf: bytes, number: int) -> bytes:
    match = re.search(rb"(?:^|[\r\n])%d 0 obj\s*(.*?)\s*endobj" % number, pdf, re.S)
    if match is None:
        raise ValueError(f"PDF object {number} not found")
    return match.group(1)


def _reference(text: bytes, key: bytes) -> int | None:
    match = re.search(rb"/" + key + rb"\s+(\d+)\s+0\s+R", text)
    return int(match.group(1)) if match else None


def _text_string(text: str) -> bytes:
    """A PDF text string: UTF-16BE with its byte-order mark, in hex (any title, no escaping)."""
    return b"<FEFF" + text.encode("utf-16-be").hex().upper().encode() + b">"


def page_references(pdf: bytes) -> list[int]:
    """Object numbers of the pages, in reading order."""
    trailer = _TRAILER.findall(pdf)
    if not trailer:
        raise ValueError("PDF has no classic trailer")
    root = _reference(trailer[-1], b"Root")
    pages = _reference(_object(pdf, root), b"Pages") if root is not None else None
    if pages is None:
        raise ValueError("PDF catalog names no page tree")
    kids = re.search(rb"/Kids\s*\[(.*?)\]", _object(pdf, pages), re.S)
    if kids is None:
        raise ValueError("PDF page tree has no /Kids")
    return [int(n) for n in re.findall(rb"(\d+)\s+0\s+R", kids.group(1))]


def add_outline(pdf: bytes, items, /) -> bytes:
    """``pdf`` with one top-level bookmark per ``items`` entry (title, 0-based page index), in the
    given order, each opening its page fitted to the window; ``pdf`` unchanged when ``items`` is empty."""
    items = [(str(title), int(page)) for title, page in items]
    if not items:
        return pdf
    startxref = _STARTXREF.search(pdf)
    trailers = _TRAILER.findall(pdf)
    if startxref is None or not trailers:
        raise ValueError("PDF does not end in a classic trailer and startxref")
    trailer = trailers[-1]
    size = int(re.search(rb"/Size\s+(\d+)", trailer).group(1))
    root = _reference(trailer, b"Root")
    info = _reference(trailer, b"Info")
    catalog = _object(pdf, root)
    pages = page_references(pdf)
    for title, page in items:
        if not 0 <= page < len(pages):
            raise ValueError(f"bookmark {title!r}: page {page + 1} of a {len(pages)}-page PDF")
    outline, first = size, size + 1
    numbers = list(range(first, first + len(items)))
    objects = {outline: b"<< /Type /Outlines /First %d 0 R /Last %d 0 R /Count %d >>"
               % (numbers[0], numbers[-1], len(items))}
    for k, ((title, page), number) in enumerate(zip(items, numbers)):
        links = b"".join([b" /Prev %d 0 R" % numbers[k - 1] if k > 0 else b"",
                          b" /Next %d 0 R" % numbers[k + 1] if k + 1 < len(numbers) else b""])
        objects[number] = (b"<< /Title " + _text_string(title) + b" /Parent %d 0 R" % outline + links
                           + b" /Dest [ %d 0 R /Fit ] >>" % pages[page])
    body = catalog.strip()
    if not (body.startswith(b"<<") and body.endswith(b">>")) or b"/Outlines" in body:
        raise ValueError("PDF catalog is not a plain dictionary without an outline")
    objects[root] = body[:-2].rstrip() + b" /Outlines %d 0 R /PageMode /UseOutlines >>" % outline
    update = bytearray(b"\n" if not pdf.endswith(b"\n") else b"")
    offsets = {}
    for number in sorted(objects):
        offsets[number] = len(pdf) + len(update)
        update += b"%d 0 obj\n" % number + objects[number] + b"\nendobj\n"
    xref = len(pdf) + len(update)
    update += b"xref\n"
    for number in sorted(objects):           # one subsection per object: numbers need not be contiguous
        update += b"%d 1\n%010d 00000 n \n" % (number, offsets[number])
    update += (b"trailer\n<< /Size %d /Root %d 0 R" % (first + len(items), root)
               + (b" /Info %d 0 R" % info if info is not None else b"")
               + b" /Prev %d >>\nstartxref\n%d\n%%%%EOF\n" % (int(startxref.group(1)), xref))
    return pdf + bytes(update)
