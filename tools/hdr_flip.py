#!/usr/bin/env python3
"""Mean HDR-FLIP of a test image against a reference, for the conformance suite.

Usage:
  hdr_flip.py --check            exit 0 when flip_evaluator (and numpy, which it needs to load
                                 images) import, 3 when they do not
  hdr_flip.py REFERENCE TEST     print the mean HDR-FLIP error of TEST against REFERENCE (EXR files)

The suite calls this only when --check succeeds and runs without FLIP otherwise
(pip install flip-evaluator adds it).
"""
import sys

UNAVAILABLE = 3


def main(argv):
    try:
        import numpy  # noqa: F401  flip_evaluator returns its images as numpy arrays
        import flip_evaluator as flip
    except ImportError:
        return UNAVAILABLE
    if argv[1:] == ["--check"]:
        return 0
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    try:
        _, mean, _ = flip.evaluate(argv[1], argv[2], "HDR")
    except Exception as error:  # the suite records no FLIP for this case
        sys.stderr.write("hdr_flip.py: %s\n" % error)
        return 1
    print(repr(float(mean)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
