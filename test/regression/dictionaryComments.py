#!/usr/bin/python3
"""The option lists in the comments of the project's dictionaries against what the solver takes:

    dictionaryComments.py SOLVER PROJECT_DIR WORK_DIR

A line `key: value   # a | b | c ...` lists the choices of the key (in the tracked dictionaries of
tutorials/, etc/schemes/, test/ and benchmarks/, and in the dictionary examples of doc/*.md).
Where the value is a model of a family (`SOLVER -listModels`), the list must name every model of
the family that is not experimental, and nothing the family does not register. Any other list is
held against the `valid: (...)` the solver prints for a value it does not take: the value is
replaced by `_` in a copy of the case the line belongs to (a decomposeParDict on 2 MPI ranks), and
every other line of the same key and the same choices is held against that answer. Prints each
list and ok or FAIL; exits 1 on any FAIL, or on a list that nothing could check.
"""
import os
import re
import shutil
import subprocess
import sys

LINE = re.compile(r'^\s*([A-Za-z]+):\s*"?([A-Za-z0-9]+)"?\s+#\s*([A-Za-z0-9]+(?: \| [A-Za-z0-9]+)+)')


def families(solver):
    """{family: (every name, the experimental names)} from -listModels"""
    listed = subprocess.run([solver, '-listModels'], capture_output=True, text=True, check=True).stdout
    result = {}
    for line in listed.splitlines():
        if not line or line[0] in ' *':
            continue
        family, _, names = line.partition(':')
        names = names.split()
        result[family.strip()] = ({n.rstrip('*') for n in names}, {n.rstrip('*') for n in names if n.endswith('*')})
    return result


def lines(project):
    """(file, line number, key, value, [choices]) of every option list"""
    tracked = subprocess.run(['git', '-C', project, 'ls-files'], capture_output=True, text=True,
                             check=True).stdout.split()
    for path in tracked:
        top = path.split('/')[0]
        dictionary = top in ('tutorials', 'etc', 'test', 'benchmarks') and '/system/' in '/' + path \
            or path.startswith('etc/schemes/') or '/constant/' in path
        if not (dictionary or (top == 'doc' and path.endswith('.md'))):
            continue
        with open(os.path.join(project, path), errors='replace') as f:
            for number, text in enumerate(f, 1):
                found = LINE.match(text)
                if found:
                    yield path, number, found.group(1), found.group(2), found.group(3).split(' | ')


def probe(solver, project, work, path, number, value):
    """The solver's valid choices for the value on line `number` of `path`, from a copy of its case"""
    parts = path.split('/')
    if 'system' not in parts and 'constant' not in parts:
        return None
    cut = max(i for i, p in enumerate(parts) if p in ('system', 'constant'))
    case = os.path.join(project, *parts[:cut])
    if not os.path.exists(os.path.join(case, 'system', 'particleDict')):
        return None
    copy = os.path.join(work, 'probe')
    shutil.rmtree(copy, ignore_errors=True)
    shutil.copytree(case, copy, ignore=shutil.ignore_patterns('[0-9]*', 'postProcessing', 'log.*', 'cases'))
    generator = os.path.join(os.path.dirname(solver), 'mpsParticleGen')
    subprocess.run([generator, '-case', copy], capture_output=True, check=True)
    target = os.path.join(copy, *parts[cut:])
    with open(target) as f:
        text = f.readlines()
    text[number - 1] = re.sub(r'(:\s*"?)' + value + r'\b', r'\1_', text[number - 1], count=1)
    with open(target, 'w') as f:
        f.writelines(text)
    command = [solver, '-case', copy]
    env = dict(os.environ, OMP_NUM_THREADS='1')
    if parts[-1] == 'decomposeParDict':
        if os.geteuid() == 0:
            env.update(OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
        with open(target) as f:
            ranks = re.search(r'^numberOfSubdomains:\s*(\d+)', f.read(), re.M)
        command = ['mpirun', '-np', ranks.group(1) if ranks else '2', '--oversubscribe'] + command + ['-parallel']
    run = subprocess.run(command, capture_output=True, text=True, env=env, timeout=300)
    answer = re.search(r"unknown value '_'.*valid: \(([^)]*)\)", run.stdout + run.stderr)
    return set(answer.group(1).split()) if answer else None


def main():
    solver, project, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    known = families(solver)
    found = list(lines(project))

    def family_of(value, choices):
        return next((f for f, (names, _) in known.items() if value in names and set(choices) <= names), None) \
            or next((f for f, (names, _) in known.items() if value in names), None)

    # Each list that is no family's, asked of the solver once, in the first case that has it
    probed = {}
    for path, number, key, value, choices in found:
        signature = (key, frozenset(choices))
        if family_of(value, choices) is None and probed.get(signature) is None:
            probed[signature] = probe(solver, project, work, path, number, value)
    failures = 0
    for path, number, key, value, choices in found:
        where = f'{path}:{number}: {key}: {value} # {" | ".join(choices)}'
        family = family_of(value, choices)
        if family:
            names, experimental = known[family]
            missing, unknown = names - experimental - set(choices), set(choices) - names
            ok = not missing and not unknown
            detail = '' if ok else f' (the {family} family: {" ".join(sorted(names))}; ' \
                f'missing {" ".join(sorted(missing)) or "none"}, not registered {" ".join(sorted(unknown)) or "none"})'
        else:
            valid = probed[(key, frozenset(choices))]
            ok = valid is not None and set(choices) == valid
            detail = '' if ok else (' (checked by nothing: no case of the project has this list; put it in one, '
                                    'or take it out)' if valid is None else
                                    f' (the solver takes: {" ".join(sorted(valid))})')
        failures += not ok
        print(f'{"ok:  " if ok else "FAIL:"} {where}{detail}')
    print('PASS (dictionaryComments)' if failures == 0 else f'FAIL: {failures} lists')
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
