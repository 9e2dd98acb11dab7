# Sourced by the test scripts: override dictionary entries of a case, as a user would edit them.
#     setEntries CASE_DIR [key value]...
# A key is a top-level entry of system/controlDict, or DICT.KEY for the (first) entry KEY at any
# depth of the dictionary DICT in system/ or constant/ (mpsSchemes.beta, particleDict.particleSpacing).
# Stops at "--" and leaves the rest in the array setEntriesRest.
setEntries()
{
    local work=$1 dict key file
    shift
    while [ $# -ge 2 ] && [ "$1" != "--" ]; do
        case "$1" in
            *.*)
                dict=${1%%.*}; key=${1#*.}
                file="$work/system/$dict"; [ -f "$file" ] || file="$work/constant/$dict"
                [ -f "$file" ] || { echo "setEntries: no dictionary '$dict' in system/ or constant/" >&2; return 1; }
                grep -qE "^ *$key:" "$file" || { echo "setEntries: no '$key' in $dict" >&2; return 1; }
                sed -i -E "0,/^( *)$key:.*/s//\\1$key: $2/" "$file" ;;
            *)
                grep -q "^$1:" "$work/system/controlDict" || { echo "setEntries: no '$1' in controlDict" >&2; return 1; }
                sed -i "s|^$1:.*|$1: $2|" "$work/system/controlDict" ;;
        esac
        shift 2
    done
    [ "${1:-}" = "--" ] && shift
    setEntriesRest=("$@")
}
