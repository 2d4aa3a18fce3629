#!/usr/bin/env python3
"""Checks the repository's references to its own model reference, docs/model.md.

Code comments, help texts, data-file headers and the other documents cite sections of
docs/model.md by their heading anchors: `docs/model.md#one-cycle` in code, `model.md#one-cycle`
in a Markdown link, and a list after one citation may name further anchors of the same
document (`docs/model.md#simulation, #metrics`). This script fails, naming file and line, when

  - a citation names an anchor that docs/model.md has no heading for;
  - a file cites the workspace specification ("SPEC 7.2"), which is not part of the repository;
  - a comment names an issue or a session ("issue 10", "session 5") instead of a reason.

Usage: check_references.py REPOSITORY_ROOT [--self-test]
Anchors follow GitHub's rule: the heading's text in lowercase, punctuation other than hyphens
and spaces dropped, spaces turned into hyphens, a repeated anchor suffixed -1, -2, ...
"""
import pathlib
import re
import subprocess
import sys

SOURCE_SUFFIXES = {".cc", ".h", ".py", ".sh", ".txt", ".cmake", ".cfg", ".csv", ".md", ".pyi"}
# files whose words are not the project's: planted inputs of tests, and this checker's own
# planted defects (docs/model.md itself is read for its headings)
SKIPPED_PREFIXES = ("tests/scenarios/malformed/", "tests/fuzz/regressions/", "tests/docs/")

CITATION = re.compile(r"(?:docs/)?model\.md((?:#[a-z0-9-]+(?:,\s*|\s+and\s+|\s+to\s+)?)+)")
ANCHOR = re.compile(r"#([a-z0-9-]+)")
SPEC = re.compile(r"\bSPEC\s+\d")
HISTORY = re.compile(r"\b(?:issue|session)s?\s+#?\d+", re.IGNORECASE)
COMMENT = {".cc": "//", ".h": "//", ".py": "#", ".sh": "#", ".txt": "#", ".cmake": "#", ".cfg": "#", ".pyi": "#"}


def slug(heading: str) -> str:
    text = heading.strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(model_text: str) -> set:
    seen = {}
    out = set()
    in_code = False
    for line in model_text.splitlines():
        if line.startswith("```"):
            in_code = not in_code
            continue
        m = re.match(r"^(#{1,6})\s+(.*?)\s*#*\s*$", line)
        if in_code or not m:
            continue
        base = slug(m.group(2))
        n = seen.get(base, 0)
        seen[base] = n + 1
        out.add(base if n == 0 else f"{base}-{n}")
    return out


def comment_part(path: pathlib.Path, line: str) -> str:
    """The part of a line that is a comment (whole line for documents)."""
    marker = COMMENT.get(path.suffix)
    if marker is None:
        return line
    i = line.find(marker)
    return "" if i < 0 else line[i:]


def check_text(name: str, text: str, known: set) -> list:
    path = pathlib.Path(name)
    problems = []
    for number, line in enumerate(text.splitlines(), 1):
        for cite in CITATION.finditer(line):
            for a in ANCHOR.findall(cite.group(1)):
                if a not in known:
                    problems.append(f"{name}:{number}: docs/model.md has no section '#{a}'")
        if SPEC.search(line):
            problems.append(f"{name}:{number}: cites the workspace SPEC; cite docs/model.md#<section> instead")
        comment = comment_part(path, line)
        if comment and HISTORY.search(comment):
            problems.append(f"{name}:{number}: names an issue or a session; say the reason instead")
    return problems


def tracked_files(root: pathlib.Path) -> list:
    listed = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard"], cwd=root,
                            capture_output=True, text=True)
    if listed.returncode == 0 and listed.stdout.strip():
        names = listed.stdout.split()
    else:  # not a git checkout: every file under the root but build folders
        names = [str(p.relative_to(root)) for p in root.rglob("*") if p.is_file()
                 and not any(part.startswith("build") or part.startswith(".") for part in p.relative_to(root).parts)]
    return sorted(n for n in names if pathlib.Path(n).suffix in SOURCE_SUFFIXES
                  and not n.startswith(SKIPPED_PREFIXES) and n != "docs/model.md")


def self_test() -> int:
    """The checks must be able to fail: planted defects are each reported."""
    known = anchors("# The dta model\n## One cycle\n```\n## Not a heading\n```\n## Metrics\n### Metrics\n")
    assert known == {"the-dta-model", "one-cycle", "metrics", "metrics-1"}, known
    good = "// the order of docs/model.md#one-cycle, #metrics and #metrics-1\n"
    assert check_text("a.cc", good, known) == [], check_text("a.cc", good, known)
    planted = {
        "a.cc": "// see docs/model.md#one-cycle, #no-such-section\n",
        "b.md": "as [model](model.md#missing) says\n",
        "c.h": "// step (a) of SPEC 6.1\n",
        "d.cc": "int x;  // added for issue 10\n",
        "e.sh": "# measured in session 5\n",
    }
    for name, text in planted.items():
        if len(check_text(name, text, known)) != 1:
            print(f"self-test: the planted defect in {name} was not reported exactly once")
            return 1
    # "issue" in code (not a comment) is not history
    assert check_text("f.cc", 'std::string s = "issue 3";\n', known) == []
    print("self-test: every planted defect reported")
    return 0


def main() -> int:
    if len(sys.argv) < 2:
        print("usage: check_references.py REPOSITORY_ROOT [--self-test]", file=sys.stderr)
        return 2
    if "--self-test" in sys.argv[2:]:
        return self_test()
    root = pathlib.Path(sys.argv[1]).resolve()
    model = root / "docs" / "model.md"
    if not model.is_file():
        print(f"{model}: missing: the code cites its sections")
        return 1
    known = anchors(model.read_text(encoding="utf-8"))
    problems = []
    files = tracked_files(root)
    for name in files:
        try:
            text = (root / name).read_text(encoding="utf-8")
        except (UnicodeDecodeError, FileNotFoundError):
            continue
        problems += check_text(name, text, known)
    for p in problems:
        print(p)
    print(f"check_references: {len(files)} files, {len(known)} sections, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
