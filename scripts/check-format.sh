#!/usr/bin/env bash
# Checks the files changed between BASE and the working tree (committed, staged, unstaged and
# untracked changes; deleted files are skipped):
#   - C++ (.cpp, .hpp): `clang-format --dry-run --Werror` with the top-level .clang-format;
#   - C++, CMake (CMakeLists.txt, *.cmake, *.cmake.in) and Python (*.py): no added or changed line
#     longer than 120 columns (Markdown and other files are exempt).
# Usage: scripts/check-format.sh [BASE]
#   BASE defaults to the merge-base with origin/main when that exists and is not HEAD itself,
#   else HEAD~1; in a clone with a single commit every file is checked.
# Environment: CLANG_FORMAT (default clang-format; the style is tuned for clang-format 14).
# Exits 1 with the commands that fix the problems, 2 on a usage or setup error.
set -euo pipefail
export LC_ALL=C.UTF-8  # ${#line} counts characters, not bytes

max_columns=120
clang_format=${CLANG_FORMAT:-clang-format}

cd "$(git rev-parse --show-toplevel)"

if [[ $# -gt 1 ]]; then
  echo "usage: $0 [BASE]" >&2
  exit 2
fi

if [[ $# -eq 1 ]]; then
  base=$1
  if ! git rev-parse --verify --quiet "${base}^{commit}" >/dev/null; then
    echo "check-format: '${base}' is not a commit" >&2
    exit 2
  fi
  base_description=$base
else
  base=""
  if git rev-parse --verify --quiet origin/main >/dev/null; then
    merge_base=$(git merge-base HEAD origin/main || true)
    if [[ -n "$merge_base" && "$merge_base" != "$(git rev-parse HEAD)" ]]; then
      base=$merge_base
      base_description="merge-base with origin/main ($(git rev-parse --short "$base"))"
    fi
  fi
  if [[ -z "$base" ]] && git rev-parse --verify --quiet 'HEAD~1^{commit}' >/dev/null; then
    base=HEAD~1
    base_description="HEAD~1 ($(git rev-parse --short HEAD~1))"
  fi
  if [[ -z "$base" ]]; then
    # A single commit (e.g. a shallow clone): compare with the empty tree, i.e. check every file.
    base=$(git hash-object -t tree /dev/null)
    base_description="the empty tree (single commit: every file)"
  fi
fi

if ! command -v "$clang_format" >/dev/null 2>&1; then
  echo "check-format: $clang_format not found; install it (scripts/install-dependencies.sh installs clang-format)" >&2
  exit 2
fi
version=$("$clang_format" --version)
if [[ ! "$version" =~ version\ 14\. ]]; then
  echo "check-format: warning: the style is tuned for clang-format 14, this is: $version" >&2
fi

is_cpp() { [[ "$1" == *.cpp || "$1" == *.hpp ]]; }
is_length_checked() {
  case "$1" in
    *.cpp | *.hpp | *.py | *.cmake | *.cmake.in | CMakeLists.txt | */CMakeLists.txt) return 0 ;;
    *) return 1 ;;
  esac
}

# Changed files that still exist: tracked changes against BASE, plus untracked files.
mapfile -d '' -t changed < <(
  {
    git diff -z --name-only --no-renames --diff-filter=d "$base" --
    git ls-files -z --others --exclude-standard
  } | sort -zu
)

cpp_files=()
length_files=()
for f in "${changed[@]}"; do
  [[ -f "$f" ]] || continue
  if is_cpp "$f"; then cpp_files+=("$f"); fi
  if is_length_checked "$f"; then length_files+=("$f"); fi
done

echo "check-format: against ${base_description}:" \
  "${#cpp_files[@]} C++ file(s), ${#length_files[@]} file(s) for line length"

status=0

# clang-format on whole files.
unformatted=()
for f in "${cpp_files[@]}"; do
  if ! "$clang_format" --dry-run --Werror "$f" >/dev/null 2>&1; then
    unformatted+=("$f")
  fi
done
if [[ ${#unformatted[@]} -gt 0 ]]; then
  status=1
  echo
  echo "check-format: not formatted with clang-format (first differences below):"
  for f in "${unformatted[@]}"; do
    echo "  $f"
  done
  for f in "${unformatted[@]}"; do
    "$clang_format" --dry-run "$f" 2>&1 | head -n 12 | sed 's/^/    /' || true
  done
fi

# Added or changed lines longer than max_columns (untracked files: every line).
long_lines=()
record_long_lines() {  # reads a unified diff with -U0 on stdin
  local file="" new_line=0 in_header=0 line
  while IFS= read -r line; do
    case "$line" in
      'diff --git '*)
        in_header=1
        ;;
      '+++ '*)
        if [[ $in_header -eq 1 ]]; then
          file=${line#+++ }
          file=${file#b/}
          continue
        fi
        ;;
      '@@ '*)
        # @@ -a[,b] +c[,d] @@
        in_header=0
        new_line=${line#*+}
        new_line=${new_line%%[, ]*}
        continue
        ;;
    esac
    case "$line" in
      '+'*)
        local text=${line:1}
        if [[ ${#text} -gt $max_columns ]]; then
          long_lines+=("$file:$new_line: ${#text} columns")
        fi
        new_line=$((new_line + 1))
        ;;
    esac
  done
}
tracked_length_files=()
for f in "${length_files[@]}"; do
  if git ls-files --error-unmatch -- "$f" >/dev/null 2>&1; then
    tracked_length_files+=("$f")
  else
    n=0
    while IFS= read -r line || [[ -n "$line" ]]; do
      n=$((n + 1))
      if [[ ${#line} -gt $max_columns ]]; then
        long_lines+=("$f:$n: ${#line} columns")
      fi
    done <"$f"
  fi
done
if [[ ${#tracked_length_files[@]} -gt 0 ]]; then
  record_long_lines < <(git diff -U0 --no-color --no-ext-diff --no-renames "$base" -- "${tracked_length_files[@]}")
fi
if [[ ${#long_lines[@]} -gt 0 ]]; then
  status=1
  echo
  echo "check-format: changed lines longer than ${max_columns} columns:"
  printf '  %s\n' "${long_lines[@]}"
fi

if [[ $status -ne 0 ]]; then
  echo
  echo "To fix:"
  if [[ ${#unformatted[@]} -gt 0 ]]; then
    printf '  %s -i' "$clang_format"
    printf ' %q' "${unformatted[@]}"
    echo
  fi
  if [[ ${#long_lines[@]} -gt 0 ]]; then
    echo "  wrap the long lines above by hand (clang-format -i first for C++: it wraps code, and comments it can;"
    echo "  string literals, long comments, CMake and Python are yours to wrap)"
  fi
  echo "  then run: scripts/check-format.sh${1:+ $1}"
  exit 1
fi
echo "check-format: OK"
