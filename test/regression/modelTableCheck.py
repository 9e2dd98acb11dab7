#!/usr/bin/python3
"""The developer guide's table of model families against the solver's own tables: every family
`mpsOvertoppingFoam -listModels` prints is a row of doc/developerGuide.md, with the same names.

    modelTableCheck.py SOLVER DEVELOPER_GUIDE

Prints each family and PASS or FAIL; exits 1 on a difference.
"""
import re
import subprocess
import sys


def main():
    solver, guide = sys.argv[1], sys.argv[2]
    listed = subprocess.run([solver, '-listModels'], capture_output=True, text=True, check=True).stdout
    registered = {}
    for line in listed.splitlines():
        if not line or line[0] in ' *':
            continue  # the notes on the experimental models
        family, _, names = line.partition(':')
        if names:
            registered[family.strip()] = set(name.rstrip('*') for name in names.split())
    documented = {}
    for line in open(guide):
        cells = [cell.strip() for cell in line.strip().strip('|').split('|')]
        if len(cells) == 4 and cells[0] in registered:
            documented[cells[0]] = set(re.findall(r'`([A-Za-z0-9]+)`', cells[3]))
    failures = 0
    for family, names in sorted(registered.items()):
        table = documented.get(family)
        ok = table == names
        failures += not ok
        detail = '' if ok else (f': no row in {guide}' if table is None else
                                f': the guide has {sorted(table)}, the solver {sorted(names)}')
        print(f'{"PASS" if ok else "FAIL"}: {family}{detail}')
    print('PASS (modelTable)' if failures == 0 else f'FAIL: {failures} families')
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
