#!/usr/bin/python3
"""Runs the snippets a document marks runnable and checks what they print.

  doc_snippets.py SOURCE_DIR BIN_DIR DOC.md
  doc_snippets.py --self-test       (the matching rules below, on cases that must pass and fail)

In the Markdown, a fenced block right after `<!-- runnable -->` is run: ```sh (bash,
-e -u -o pipefail) or ```python (Debian's /usr/bin/python3, which has matplotlib and
h5py). The snippets of one document run in order in one fresh folder holding `configs`,
`tools`, `tests`, `docs` (the source tree's) and `build/bin` (this build), with `hdisim`
on PATH and, when this build has the Python module, `build/python` on PYTHONPATH, so a
snippet uses the files the ones before it wrote. Each must exit 0.

A fenced block right after `<!-- output -->` is what the runnable snippet before it
prints (stdout and stderr): its lines must appear in that order among the printed
lines. A line `...` stands for any lines, `...` inside a line for any text, integers
agree exactly and other numbers to 1e-3 relative or one unit of the last digit shown,
whichever is larger (the figures a document quotes, not their round-off).

The snippets are meant to run on small grids and short runs: ctest gives each document
its own test (DocSnippets.<file>), which should stay within seconds.
"""
import os
import re
import subprocess
import sys
import tempfile

NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def blocks(path):
    """(kind, language, first line number, text) for each marked fenced block."""
    lines = open(path, encoding="utf-8").read().split("\n")
    out, k = [], 0
    while k < len(lines):
        mark = lines[k].strip()
        if mark in ("<!-- runnable -->", "<!-- output -->"):
            j = k + 1
            while j < len(lines) and not lines[j].strip():
                j += 1
            if j >= len(lines) or not lines[j].startswith("```"):
                sys.exit(f"{path}:{k + 1}: error: {mark} must be followed by a fenced code block")
            language = lines[j][3:].strip()
            end = j + 1
            while end < len(lines) and not lines[end].startswith("```"):
                end += 1
            if end >= len(lines):
                sys.exit(f"{path}:{j + 1}: error: unclosed code block")
            out.append(("run" if "runnable" in mark else "output", language, j + 2, "\n".join(lines[j + 1:end])))
            k = end
        k += 1
    return out


def numbers_agree(expected, got):
    """`got` is the number `expected` shows, to 1e-3 or one unit of its last digit;
    integers (counts, grid sizes) exactly."""
    if re.fullmatch(r"[-+]?\d+", expected):
        return re.fullmatch(r"[-+]?\d+", got) is not None and int(expected) == int(got)
    e, g = float(expected), float(got)
    mantissa = expected.lower().split("e")[0]
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    exponent = int(expected.lower().split("e")[1]) if "e" in expected.lower() else 0
    ulp = 10.0 ** (exponent - decimals)
    return abs(e - g) <= max(1e-3 * abs(e), ulp) * (1 + 1e-9)


def line_matches(expected, got):
    """Text equal but for `...` (any text); numbers within numbers_agree."""
    pieces = re.split(r"(\.\.\.)", expected)
    pattern = ""
    for piece in pieces:
        if piece == "...":
            pattern += "(.*?)"
            continue
        at = 0
        for m in NUMBER.finditer(piece):
            pattern += re.escape(piece[at:m.start()]) + f"(?P<n{len(pattern)}>{NUMBER.pattern})"
            at = m.end()
        pattern += re.escape(piece[at:])
    m = re.fullmatch(pattern, got.rstrip())
    if not m:
        return False
    expected_numbers = [n.group(0) for piece in pieces if piece != "..." for n in NUMBER.finditer(piece)]
    got_numbers = [v for k, v in m.groupdict().items()]
    return all(numbers_agree(e, g) for e, g in zip(expected_numbers, got_numbers))


def check_output(expected, printed):
    """The expected lines in order among the printed ones; the first that is missing, or None."""
    got = printed.split("\n")
    at = 0
    for line in expected.split("\n"):
        if line.strip() == "...":
            continue
        while at < len(got) and not line_matches(line, got[at]):
            at += 1
        if at == len(got):
            return line
        at += 1
    return None


def self_test():
    must = [("fh 1.78089e-08 nm", "fh 1.78090e-08 nm"), ("0.0147 (-0.00 %)", "0.0147 (+0.00 %)"),
            ("t = 5.0 ms", "t = 5.004 ms"), ("wrote .../results.csv", "wrote /tmp/x/out/results.csv"),
            ("| a | 9.735 |", "| a | 9.7351 |")]
    must_not = [("fh 1.78089e-08 nm", "fh 1.79e-08 nm"), ("0.72 nm", "0.74 nm"), ("ok", "ok!"),
                ("12 cases", "13 cases"), ("| a | 9.735 |", "| b | 9.735 |")]
    bad = [f"should match: {e!r} ~ {g!r}" for e, g in must if not line_matches(e, g)]
    bad += [f"should not match: {e!r} ~ {g!r}" for e, g in must_not if line_matches(e, g)]
    if check_output("a 1\n...\nc 3", "a 1\nb 2\nc 3") is not None:
        bad.append("'...' should skip lines")
    if check_output("c 3\na 1", "a 1\nb 2\nc 3") != "a 1":
        bad.append("lines should match in order")
    if bad:
        sys.exit("\n".join(bad))
    print(f"{len(must) + len(must_not) + 2} matching cases as expected")


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    source, bin_dir, doc = sys.argv[1:4]
    work = tempfile.mkdtemp(prefix="hdisim_doc_snippets_")
    for name in ("configs", "tools", "tests", "docs"):
        os.symlink(os.path.join(source, name), os.path.join(work, name))
    os.makedirs(os.path.join(work, "build"))
    os.symlink(bin_dir, os.path.join(work, "build", "bin"))
    env = dict(os.environ, PATH=bin_dir + os.pathsep + os.environ.get("PATH", ""), HDISIM_PLUGIN_PATH="")
    # This build's Python module (build/python), as docs/python.md's PYTHONPATH names it.
    python_dir = os.path.join(os.path.dirname(os.path.abspath(bin_dir)), "python")
    if os.path.isdir(python_dir):
        os.symlink(python_dir, os.path.join(work, "build", "python"))
        env["PYTHONPATH"] = os.path.join(work, "build", "python")
    ran, printed, last = 0, None, None
    for kind, language, line, text in blocks(doc):
        where = f"{doc}:{line}"
        if kind == "output":
            if printed is None:
                sys.exit(f"{where}: error: an output block needs a runnable snippet before it")
            missing = check_output(text, printed)
            if missing is not None:
                sys.exit(f"{where}: error: the snippet at {last} did not print\n  {missing}\nIt printed:\n{printed}")
            continue
        if language in ("sh", "bash"):
            command = ["bash", "-euo", "pipefail", "-c", text]
        elif language == "python":
            command = ["/usr/bin/python3", "-c", text]
        else:
            sys.exit(f"{where}: error: runnable blocks are sh or python, got '{language}'")
        r = subprocess.run(command, cwd=work, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        printed, last = r.stdout, where
        if r.returncode != 0:
            sys.exit(f"{where}: error: the snippet exited with {r.returncode}:\n{text}\nIt printed:\n{printed}")
        ran += 1
    if ran == 0:
        sys.exit(f"{doc}: error: no <!-- runnable --> snippet")
    print(f"{doc}: {ran} snippet(s) ran, in {work}")
    subprocess.run(["rm", "-rf", work])


if __name__ == "__main__":
    main()
