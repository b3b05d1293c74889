#!/usr/bin/python3
"""Size rule of the code base (docs/architecture.md): no C++ source file over 600 lines and
no function body over 120 lines, in src/, include/, apps/, tests/, bench/ and any front end.
Functions are found by brace matching: a '{' that opens at namespace or class level and is
preceded by a ')' (after qualifiers such as const, noexcept, override, -> T) starts a
function body; everything up to its matching '}' counts, lambdas included. Comments,
string and character literals are skipped. Prints every breach; exits 1 if there is any.
   check_sizes.py ROOT [--max-file N] [--max-function N]"""
import argparse, pathlib, re, sys

DIRS = ("src", "include", "apps", "tests", "bench", "python", "mpi", "paper")

def strip(text):
    """The text with comments and literals blanked (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i)); i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j])); i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j])); i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(re.sub(r"[^\n]", " ", text[i:j])); i = j
        else:
            out.append(c); i += 1
    return "".join(out)

HEAD = re.compile(r"\)\s*(const|noexcept(\([^)]*\))?|override|final|mutable|->\s*[\w:<>,\s&*]+|\s)*$")

def functions(code):
    """(first line, last line) of each function body."""
    stack, found, line = [], [], 1
    for i, c in enumerate(code):
        if c == "\n":
            line += 1
        elif c == "{":
            in_function = any(kind == "f" for kind, _ in stack)
            before = code[max(0, i - 400):i]
            before = before[max(before.rfind(";"), before.rfind("}"), before.rfind("{")) + 1:]
            is_fn = not in_function and HEAD.search(before.rstrip()) is not None \
                and not re.search(r"\b(if|for|while|switch|catch)\s*\(", before)
            stack.append(("f" if is_fn else "b", line))
        elif c == "}" and stack:
            kind, start = stack.pop()
            if kind == "f":
                found.append((start, line))
    return found

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("root")
    ap.add_argument("--max-file", type=int, default=600)
    ap.add_argument("--max-function", type=int, default=120)
    a = ap.parse_args()
    root = pathlib.Path(a.root)
    bad = 0
    for d in DIRS:
        for p in sorted((root / d).rglob("*")):
            if p.suffix not in (".cpp", ".hpp", ".h", ".cc") or "build" in p.parts:
                continue
            text = p.read_text(errors="replace")
            lines = text.count("\n") + 1
            rel = p.relative_to(root)
            if lines > a.max_file:
                print(f"{rel}: {lines} lines (at most {a.max_file})"); bad += 1
            for start, end in functions(strip(text)):
                if end - start + 1 > a.max_function:
                    print(f"{rel}:{start}: function of {end - start + 1} lines (at most {a.max_function})")
                    bad += 1
    print(f"size rule: {bad} breach(es)")
    return 1 if bad else 0

if __name__ == "__main__":
    sys.exit(main())
