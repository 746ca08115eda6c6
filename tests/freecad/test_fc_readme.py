"""The FreeCAD code blocks of README.md and docs/*.md run as written, in freecadcmd.

    freecadcmd -P tests/freecad -t test_fc_readme -M .

The Markdown is parsed when the module loads (tests/helpers.py: ``doc_chains``), so new
blocks are tested without touching this file; the convention (namespaces per section,
the ``<!-- test: continue | fresh | skip REASON -->`` markers, the ``print(...)  # TEXT``
and ``# == OTHER`` checks) is written at the top of tests/test_readme.py.  Here run the
blocks of kind "freecad" (they import FreeCAD, FreeCADGui, Part or Sketcher); plain Python
blocks run in the core suite (tests/test_readme.py, also inside FreeCAD by test_fc_core).
One test per chain of blocks; the documents a chain opens are closed after it.
"""
import os
import sys
import unittest

import FreeCAD

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TESTS = os.path.dirname(HERE)
for p in (ROOT, TESTS):
    if p not in sys.path:
        sys.path.insert(0, p)

from helpers import doc_chains, run_doc_block   # noqa: E402

FILES = [os.path.join(ROOT, "README.md")] + sorted(
    os.path.join(ROOT, "docs", f) for f in os.listdir(os.path.join(ROOT, "docs"))
    if f.endswith(".md"))


def freecad_chains():
    return [blocks for path in FILES for kind, blocks in doc_chains(path) if kind == "freecad"]


class ReadmeFreeCADBlocks(unittest.TestCase):
    def run_chain(self, blocks):
        before = set(FreeCAD.listDocuments())
        try:
            namespace = {"__name__": "__readme__"}
            for b in blocks:
                run_doc_block(b, namespace)
        finally:
            for name in set(FreeCAD.listDocuments()) - before:
                FreeCAD.closeDocument(name)

    def test_readme_has_freecad_blocks(self):
        readme = [b for b in (c[0] for c in freecad_chains()) if b.path.endswith("README.md")]
        self.assertTrue(readme, "README.md has no FreeCAD block any more")


def _add(blocks):
    first = blocks[0]
    stem = os.path.splitext(os.path.basename(first.path))[0].replace("-", "_")
    name = f"test_{stem}_line_{first.line}"

    def test(self):
        self.run_chain(blocks)
    test.__doc__ = f"{first.where} ({first.section}): {len(blocks)} block(s)"
    setattr(ReadmeFreeCADBlocks, name, test)


for _blocks in freecad_chains():
    _add(_blocks)


if __name__ == "__main__":
    unittest.main()
