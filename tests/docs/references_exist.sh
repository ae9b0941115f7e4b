#!/bin/sh
# Every file that a document or a code file of the repository cites must be in the repository: a
# user who clones the project has only the project. Checked: the relative links of Markdown files
# ([text](target), from the citing file's folder) and every *.md file name cited in a Markdown or
# code file (from the citing file's folder, then from the repository root). Not checked: URLs, and
# paths qualified by another repository (owner/name:path/file.md), which are that repository's.
# Usage: references_exist.sh SOURCE_DIR [SKIPPED_DIR...] (absolute, or relative to SOURCE_DIR:
# a build tree, a fixture); prints file:line of each broken reference and fails if there is one.
set -u
root=$(cd "$1" && pwd -P) || exit 2
shift
cd "$root" || exit 2

# Skipped as .gitignore does: build trees and outputs, plus the folders given.
prune="-path ./.git -o -path ./build* -o -path ./out"
for skipped in "$@"; do
  prune="$prune -o -path ./$(realpath -m --relative-to="$root" "$skipped")"
done

sources() {
  # $prune is split into words but not globbed (set -f): './build*' is find's pattern, and the
  # shell would expand it to the build trees themselves once there are two (build, build-sanitize).
  # shellcheck disable=SC2086
  set -f
  find . \( $prune \) -prune -o -type f \( -name '*.md' -o -name '*.cpp' -o -name '*.hpp' \
    -o -name '*.in' -o -name '*.yaml' -o -name '*.py' -o -name '*.sh' -o -name '*.cmake' \
    -o -name CMakeLists.txt -o -name Makefile \) -print | sed 's|^\./||' | sort
  set +f
}

# file:line:reference, one a line. URLs and other repositories' paths are matched whole, so that
# the names inside them are not taken for this repository's, and then dropped.
url='[a-z][a-z0-9+.-]*://[^][:space:])>`"]*'
other_repo='[A-Za-z0-9_.-]+/[A-Za-z0-9_.-]+:[A-Za-z0-9_./-]*'
md_name='[A-Za-z0-9_./-]*[A-Za-z0-9_-]\.md'
citations() {
  sources | tr '\n' '\0' | xargs -0 grep -HonE "$url|$other_repo$md_name|$md_name\\b" |
    grep -vE "^[^:]+:[0-9]+:($url|$other_repo)"
  sources | grep '\.md$' | tr '\n' '\0' | xargs -0 grep -HonE '\]\([^)[:space:]]+\)' |
    sed 's/:\](\(.*\))$/:\1/; s/#.*$//' | grep -vE '^[^:]+:[0-9]+:([a-z][a-z0-9+.-]*:|$)'
}

# Whether a reference names a file or folder inside the repository.
exists() {
  for candidate in "$(dirname "$1")/$2" "$2"; do
    if [ -e "$candidate" ]; then
      case "$(realpath "$candidate")/" in "$root"/*) return 0 ;; esac
    fi
  done
  return 1
}

list=$(mktemp) || exit 2
trap 'rm -f "$list"' EXIT
citations | sort -u > "$list"
checked=0
broken=0
while IFS=: read -r file line reference; do
  checked=$((checked + 1))
  if ! exists "$file" "$reference"; then
    echo "$file:$line: cites $reference, which is not in the repository"
    broken=$((broken + 1))
  fi
done < "$list"

echo "$checked references checked, $broken broken"
[ "$checked" -gt 0 ] && [ "$broken" -eq 0 ]
