#!/usr/bin/env python3
"""The two layout rules of docs/architecture.md, checked on a source tree.

1. Folder = stage prefix: a stage whose typeName is "surface.poisson" is declared in a header
   under pipeline/surface/. Every registered stage (`pedis-cli stages --json`, or --stages FILE
   with one name a line) must be found, once, in a header whose top folder is its prefix.
2. The simulator is a leaf: no file outside pipeline/simulation/, tests/ and app/ includes
   "simulation/...".

Usage: layout.py --root SOURCE_DIR (--cli PEDIS_CLI | --stages FILE)
       layout.py --self-test     (breaks each rule in a scratch tree and expects a failure)
Exit 0 when the tree keeps both rules; 1 with one line per breach.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

TYPE_NAME = re.compile(r'typeName\(\)\s*const\s*override\s*\{\s*return\s+QStringLiteral\("([a-z_]+)\.([a-z_]+)"\)')
INCLUDE_SIM = re.compile(r'^\s*#\s*include\s*[<"]simulation/', re.M)
SOURCES = ('.h', '.hpp', '.cpp', '.cc')
LEAF_USERS = ('pipeline/simulation/', 'tests/', 'app/')


def sources(root, top):
    for d, _, files in os.walk(os.path.join(root, top)):
        for f in files:
            if f.endswith(SOURCES):
                path = os.path.join(d, f)
                yield os.path.relpath(path, root).replace(os.sep, '/'), path


def check(root, stages):
    problems = []
    declared = {}
    for rel, path in sources(root, 'pipeline'):
        if not rel.endswith(('.h', '.hpp')):
            continue
        with open(path, encoding='utf-8', errors='replace') as f:
            text = f.read()
        folder = rel.split('/')[1]
        for m in TYPE_NAME.finditer(text):
            name = m.group(1) + '.' + m.group(2)
            declared.setdefault(name, []).append(rel)
            if m.group(1) != folder:
                problems.append(f'{rel}: stage "{name}" lives in pipeline/{folder}/; its prefix '
                                f'says pipeline/{m.group(1)}/ (move the file or rename the stage)')
    for name in stages:
        where = declared.get(name, [])
        if not where:
            problems.append(f'stage "{name}" is registered but no header under pipeline/ declares '
                            f'its typeName as QStringLiteral("{name}")')
        elif len(where) > 1:
            problems.append(f'stage "{name}" is declared in {len(where)} headers: {", ".join(where)}')
    for top in ('pipeline', 'widgets', 'app', 'tests', 'tools'):
        for rel, path in sources(root, top):
            if rel.startswith(LEAF_USERS):
                continue
            with open(path, encoding='utf-8', errors='replace') as f:
                text = f.read()
            for m in INCLUDE_SIM.finditer(text):
                line = text.count('\n', 0, m.start()) + 1
                problems.append(f'{rel}:{line}: includes the simulator; only pipeline/simulation/, '
                                f'tests/ and app/ may (the simulator is a leaf)')
    return problems


def registered_stages(args):
    if args.stages:
        with open(args.stages) as f:
            return [l.strip() for l in f if l.strip()]
    out = subprocess.run([args.cli, 'stages', '--json'], check=True, capture_output=True, text=True)
    return [s['type'] for s in json.loads(out.stdout)]


def self_test():
    """Each rule, broken by hand in a scratch tree, must be reported."""
    def tree(files):
        root = tempfile.mkdtemp(prefix='layout-selftest-')
        for rel, text in files.items():
            os.makedirs(os.path.dirname(os.path.join(root, rel)), exist_ok=True)
            with open(os.path.join(root, rel), 'w') as f:
                f.write(text)
        return root
    stage = 'QString typeName() const override { return QStringLiteral("%s"); }\n'
    good = {'pipeline/surface/Poisson.h': stage % 'surface.poisson',
            'pipeline/simulation/Sim.h': '#include "simulation/Other.h"\n',
            'tests/t.cpp': '#include "simulation/Sim.h"\n'}
    cases = [
        ('a good tree', good, ['surface.poisson'], 0),
        ('a stage in the wrong folder', dict(good, **{'pipeline/io/Carve.h': stage % 'reconstruction.carve'}),
         ['surface.poisson', 'reconstruction.carve'], 1),
        ('a registered stage that no header declares', good, ['surface.poisson', 'io.load_mesh'], 1),
        ('a method that includes the simulator',
         dict(good, **{'pipeline/reconstruction/Hull.cpp': '#include "simulation/Rasterizer.h"\n'}),
         ['surface.poisson'], 1),
        ('a widget that includes the simulator',
         dict(good, **{'widgets/View.cpp': '  #  include <simulation/Sim.h>\n'}), ['surface.poisson'], 1),
    ]
    failed = 0
    for what, files, stages, expected in cases:
        root = tree(files)
        try:
            found = check(root, stages)
        finally:
            shutil.rmtree(root)
        if (1 if found else 0) != expected:
            failed += 1
            print(f'self-test: {what}: expected {"a breach" if expected else "none"}, got {found}')
    print(f'{len(cases) - failed} passed, {failed} failed')
    return 1 if failed else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--root')
    ap.add_argument('--cli')
    ap.add_argument('--stages')
    ap.add_argument('--self-test', action='store_true')
    args = ap.parse_args()
    if args.self_test:
        return self_test()
    if not args.root or not (args.cli or args.stages):
        ap.error('give --root and --cli or --stages')
    stages = registered_stages(args)
    problems = check(args.root, stages)
    for p in problems:
        print(p)
    print(f'layout: {len(stages)} registered stages checked; {len(problems)} breaches')
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
