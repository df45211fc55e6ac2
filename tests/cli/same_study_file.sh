# Sourced by the calibrate tests: `same A B` compares two study files byte
# for byte, except that runs.csv's wall_seconds column (the one thing a rerun
# may change) is left out.
same() {
  case "$1" in
    *runs.csv)
      python3 - "$1" "$2" <<'PY'
import csv, sys
def rows(path):
    with open(path, newline="") as f:
        r = list(csv.reader(f))
    k = r[0].index("wall_seconds")
    return [row[:k] + row[k + 1:] for row in r]
sys.exit(0 if rows(sys.argv[1]) == rows(sys.argv[2]) else 1)
PY
      ;;
    *) cmp -s "$1" "$2" ;;
  esac
}
