#!/usr/bin/env bash
# The form of the code and the docs, checked in CI: every C++ file as .clang-format lays it out
# (clang-format 14), no function longer than the project allows (check_function_length.py),
# modules that include each other one way only (check_module_imports.py) and no broken relative
# link in README.md and doc/ (check_links.py).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
format=$(command -v clang-format-14 || command -v clang-format)
mapfile -t files < <(git ls-files '*.h' '*.hpp' '*.cpp')
if ! "$format" --dry-run -Werror "${files[@]}"; then
  echo "check_style.sh: the files above differ from .clang-format; run" \
       "'clang-format -i \$(git ls-files \"*.h\" \"*.hpp\" \"*.cpp\")'."
  exit 1
fi
echo "check_style.sh: ${#files[@]} files formatted as .clang-format says"
python3 scripts/check_function_length.py .
python3 scripts/check_links.py .
python3 scripts/check_module_imports.py .
