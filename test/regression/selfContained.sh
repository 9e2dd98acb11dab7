#!/usr/bin/env bash
# The project speaks of itself alone: no tracked file (docs, comments, dictionaries, scripts) names
# a sitting of work (the word itself), an issue by number, or a file outside the repository (a path of the machine it
# was written on, or beside the checkout).
#     selfContained.sh PROJECT_DIR
# Code identifiers that contain the word (parallelSession) are not words of their own and pass.
set -uo pipefail
cd "${1:?project directory}" || exit 1
git rev-parse --is-inside-work-tree > /dev/null 2>&1 || { echo "selfContained: not a git checkout: $PWD"; exit 1; }
failures=0
check()  # WHAT GIT_GREP_ARGS...
{
    local what=$1; shift
    local hits
    hits=$(git grep -n -I "$@" -- .)
    if [ -n "$hits" ]; then
        echo "FAIL: $what:"; echo "$hits" | head -n 20
        failures=$((failures + 1))
    else
        echo "ok:   no $what"
    fi
}
# (the patterns are spelt in parts, so that this file does not name what it looks for)
word="sess""ions?"
check "word for a sitting of work" -i -w -E "$word"
check "issue by number" -i -E "\bissues? #?[0-9]+"
beside="\.\./(sha""red|\.lib""rary)/"
check "file beside the checkout" -E "$beside"
machine="(/wo""rk/|/ho""me/[a-z]|/Us""ers/[A-Za-z])"
check "path of a machine" -E "$machine"
echo "selfContained: $failures failure(s)"
[ $failures -eq 0 ] && echo "PASS (selfContained)"
