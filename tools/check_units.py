#!/usr/bin/env python3
"""Fails when a unit conversion is written by hand outside gyrolab/core.

Non-SI units exist only as named constants in gyrolab/core/units.h (and π in
gyrolab/core/constants.h), so that every conversion is written once and gives the same bits
everywhere (../shared/design/architecture.md, "Units"). This check scans the C++ sources
(.h, .cc) of gyrolab/ and apps/, skipping gyrolab/core/ (where the conversions are defined and
tested), for:
  - a hand-written π or a multiple of it (3.14159…, 1.570796…, 4.712388…, 6.283185…) or M_PI;
  - a hand-written degree factor (57.29577…, 0.0174532…);
  - 180 next to a division (`180.0 / π`, `x * 180 / π`, `π / 180.0`, `180./`) or times π.
Unit tests in test/ folders are scanned too: they build their inputs and expected values
with core/units.h like the library does (only gyrolab/core/test, the test of the conversions
themselves, may compare them against literals).

Comments and string literals are not code and are skipped ("0°/180°" in a message, the
equation in a comment). Exit code 1 and one line per offending line (file:line and the rules it breaks), then the fix.
"""
import pathlib
import re
import sys

SCANNED = ("gyrolab", "apps")
SKIPPED = ("gyrolab/core/",)
FIX = ("use gyrolab/core/units.h (x * units::deg, q.in(units::deg), units::DegreesFromRadians, "
       "units::RadiansFromDegrees, units::kDegreesPerRadian, units::kRadiansPerDegree) "
       "or kPi/kTwoPi from gyrolab/core/constants.h")
RULES = [
    (re.compile(r"3\.14159"), "hand-written pi (3.14159...)"),
    (re.compile(r"\bM_PI\w*"), "M_PI (non-standard; use kPi or std::numbers::pi)"),
    (re.compile(r"(?<![\d.])(1\.570796|4\.712388|6\.283185)"), "hand-written multiple of pi"),
    (re.compile(r"(?<![\d.])(57\.29577|0\.0174532)"), "hand-written degree factor"),
    (re.compile(r"(?<![\w.])180(\.0*)?\s*/"), "'180 /': degrees from radians by hand"),
    (re.compile(r"/\s*180(\.0*)?(?![\w.])"), "'/ 180': radians from degrees by hand"),
    (re.compile(r"\b(pi|kPi)\s*\*\s*180(?![\w.])"), "'pi * 180': degree factor by hand"),
]


def strip_comments_and_strings(text: str) -> str:
    """Blanks comments and the contents of string and character literals, keeping newlines,
    so that line numbers stay right and only code is matched."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        nxt = text[i + 1] if i + 1 < n else ""
        if c == "/" and nxt == "/":
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif c == "/" and nxt == "*":
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c == "R" and nxt == '"':
            # Raw string R"delim( ... )delim".
            open_paren = text.find("(", i + 2)
            delim = text[i + 2:open_paren]
            j = text.find(")" + delim + '"', open_paren)
            j = n if j < 0 else j + len(delim) + 2
            out.append('R""' + "".join(ch if ch == "\n" else " " for ch in text[i + 3:j]))
            i = j
        elif c == '"' or (c == "'" and not (i > 0 and text[i - 1].isalnum())):
            # A string or character literal; a ' after a digit is a digit separator (10'000).
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + " " * max(j - i - 2, 0) + (c if j - i >= 2 else ""))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    hits = []
    for top in SCANNED:
        for path in sorted((root / top).rglob("*")):
            if path.suffix not in {".h", ".cc"}:
                continue
            rel = path.relative_to(root).as_posix()
            if rel.startswith(SKIPPED):
                continue
            code = strip_comments_and_strings(path.read_text())
            for number, line in enumerate(code.splitlines(), start=1):
                rules = [rule for pattern, rule in RULES if pattern.search(line)]
                if rules:
                    hits.append(f"{rel}:{number}: {'; '.join(rules)}")
    for hit in hits:
        print(hit)
    if hits:
        print(f"{len(hits)} hand-written unit conversion(s) outside gyrolab/core; {FIX}")
        return 1
    print("units: no hand-written unit conversion outside gyrolab/core")
    return 0


if __name__ == "__main__":
    sys.exit(main())
