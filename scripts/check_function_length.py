#!/usr/bin/env python3
"""Lists the functions longer than the project allows: 80 lines in the libraries (include/,
src/), 200 in tools/. A function is a top-level brace block (at namespace or class level) opened
after a closing parenthesis, a const/override/noexcept or a constructor's initialiser list; its
length runs from its signature's first line to its closing brace, lambdas and local classes
included. Comments, strings and character literals are skipped. Exits 1 when one is too long.

  usage: scripts/check_function_length.py [ROOT]
"""
import pathlib
import re
import sys

LIMITS = {"include": 80, "src": 80, "tools": 200}
SUFFIXES = {".h", ".hpp", ".cpp"}


def strip_code(text):
    """The text with comments, strings and character literals blanked, newlines kept."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(code):
    """(first line, last line) of every function body in the blanked code, 1-based."""
    found = []
    stack = []  # per open brace: (is_function, signature start line)
    line = 1
    last_stmt_end = 0  # offset just after the last ';', '{' or '}' at the current level
    in_function = 0
    for i, c in enumerate(code):
        if c == "\n":
            line += 1
        elif c == "{":
            head = code[last_stmt_end:i]
            is_function = False
            if in_function == 0:
                stripped = re.sub(r"\s+", " ", head).strip()
                stripped = re.sub(r"^(public|private|protected)\s*:", "", stripped).strip()
                if re.search(r"\)\s*(const|override|noexcept|final|\s)*(->[^{]*)?$", stripped) or \
                        re.search(r"\)\s*:\s*.*\)$", stripped):
                    is_function = not re.match(r"(namespace|class|struct|enum|union|extern)\b", stripped) \
                        and not re.search(r"=\s*$", stripped)
            if is_function:
                offset = len(head) - len(head.lstrip())
                start = code.count("\n", 0, last_stmt_end + offset) + 1
                stack.append((True, start))
                in_function += 1
            else:
                stack.append((False, line))
            last_stmt_end = i + 1
        elif c == "}":
            if stack:
                is_function, start = stack.pop()
                if is_function:
                    in_function -= 1
                    found.append((start, line))
            last_stmt_end = i + 1
        elif c == ";" or (c == ":" and re.search(r"(public|private|protected)\s*$", code[last_stmt_end:i])):
            last_stmt_end = i + 1
        elif c == "#" and (i == 0 or code[i - 1] == "\n"):
            # A preprocessor line ends a statement head.
            j = code.find("\n", i)
            last_stmt_end = len(code) if j < 0 else j
    return found


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
    too_long = []
    for folder, limit in LIMITS.items():
        for path in sorted((root / folder).rglob("*")):
            if path.suffix not in SUFFIXES or not path.is_file():
                continue
            code = strip_code(path.read_text(errors="replace"))
            for start, end in functions(code):
                length = end - start + 1
                if length > limit:
                    too_long.append((length, limit, path.relative_to(root), start))
    for length, limit, path, start in sorted(too_long, reverse=True):
        print(f"{path}:{start}: a function of {length} lines (at most {limit} here)")
    if too_long:
        print(f"check_function_length: {len(too_long)} functions too long")
        return 1
    print("check_function_length: every function within its limit")
    return 0


if __name__ == "__main__":
    sys.exit(main())
