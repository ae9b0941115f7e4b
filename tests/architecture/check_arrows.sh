#!/usr/bin/env bash
# The one-way arrows of docs/design-notes.md: a source or header of a room includes headers of
# its own room and of the rooms below it only, and only the command line includes CLI11. Prints
# FILE:LINE and the arrow each offending include breaks; exit 1 if there is one.
# Usage: check_arrows.sh SOURCE_DIR
set -u
root=${1:?usage: check_arrows.sh SOURCE_DIR}
# Bottom first; a room may include the rooms left of it.
rooms=(models estimators analysis parsing recorded sampling config store runner plots cli)
order="${rooms[*]}"
order=${order// / <- }

rank_of() {
  local i
  for i in "${!rooms[@]}"; do
    if [[ ${rooms[$i]} == "$1" ]]; then echo "$i"; return; fi
  done
  echo -1
}

folder_of() {
  case $1 in
    models | estimators | analysis | cli) echo "$root/$1" ;;
    *) echo "$root/campaign/$1" ;;
  esac
}

bad=0
# A folder of campaign/ that is not a room of the order would escape the check.
for d in "$root"/campaign/*/; do
  [[ -d $d ]] || continue
  name=$(basename "$d")
  if [[ $(rank_of "$name") -lt 0 ]]; then
    echo "campaign/$name/: not a room of the order $order; add it to $0 and docs/design-notes.md"
    bad=1
  fi
done

for room in "${rooms[@]}"; do
  dir=$(folder_of "$room")
  [[ -d $dir ]] || continue
  rank=$(rank_of "$room")
  while IFS= read -r hit; do
    file=${hit%%:*}
    rest=${hit#*:}
    line=${rest%%:*}
    text=${rest#*:}
    if [[ $text =~ [\<\"]CLI/ ]]; then
      if [[ $room != cli ]]; then
        echo "${file#"$root"/}:$line: $room includes CLI11; only cli parses command lines"
        bad=1
      fi
      continue
    fi
    [[ $text =~ [\<\"]fdi/([A-Za-z0-9_]+)/ ]] || continue
    target=${BASH_REMATCH[1]}
    trank=$(rank_of "$target")
    if [[ $trank -lt 0 ]]; then
      echo "${file#"$root"/}:$line: $room includes fdi/$target/, which is no room of the order $order"
      bad=1
    elif [[ $trank -gt $rank ]]; then
      echo "${file#"$root"/}:$line: $room includes fdi/$target/, a room above it: the arrow $target <- $room breaks the order $order"
      bad=1
    fi
  done < <(grep -rnE --include='*.cpp' --include='*.hpp' --include='*.h' --include='*.in' \
             '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"](fdi|CLI)/' "$dir" | sort)
done
if [[ $bad -eq 0 ]]; then
  echo "the arrows point one way: $order"
fi
exit $bad
