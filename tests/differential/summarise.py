#!/usr/bin/env python3
"""Summarise the long run's logs (tests/differential/long-run.sh): per group the seeds run,
agreeing and disagreeing, and the disagreements sorted into classes by their reduced batch's
state (the first class a seed's batch falls in, in the order of CLASSES below).
  tests/differential/summarise.py LOGDIR [--seeds CLASS]   (--seeds: list a class's seeds)"""
import glob
import os
import re
import sys
from collections import defaultdict

SUMMARY = re.compile(r'^(random_state\w*): seeds (\d+)-(\d+), (\d+) disagree')
HEAD = re.compile(r'^(random_state\w*) seed (\d+) disagrees: (.*)')
FIG = re.compile(r'exact ([\d.]+)% \| \+-1 ([\d.]+)% \| max (\d+) \| coverage (\d+) of (\d+)')


def parse(logdir):
    runs = defaultdict(list)  # group -> [(first, last, disagree)]
    seeds = defaultdict(dict)  # group -> seed -> block text
    for path in sorted(glob.glob(os.path.join(logdir, '*.log'))):
        cur = None
        for line in open(path, errors='replace'):
            m = SUMMARY.match(line)
            if m:
                runs[m.group(1)].append((int(m.group(2)), int(m.group(3)), int(m.group(4))))
                cur = None
                continue
            m = HEAD.match(line)
            if m:
                cur = [m.group(1), int(m.group(2)), [line]]
                seeds[cur[0]][cur[1]] = cur[2]
                continue
            if cur and line.startswith('  '):
                cur[2].append(line)
            else:
                cur = None
    return runs, seeds


def alone(text, what):
    m = re.search(r'with the %s state alone it (agrees|disagrees)' % what, text)
    return m and m.group(1) == 'disagrees'


# (name, test over the block's text): the first that holds names the seed's class.
CLASSES = [
    ('the batch alone agrees (needs an earlier batch)', lambda t: 'that batch alone agrees' in t),
    ('disagrees without the groups\' state (the base group\'s)', lambda t: 'without the group\'s state it disagrees' in t),
    ('texture state alone disagrees', lambda t: alone(t, 'texture')),
    ('raster state alone disagrees', lambda t: alone(t, 'raster')),
    ('fog state alone disagrees', lambda t: alone(t, 'fog')),
    ('fragment state alone disagrees', lambda t: alone(t, 'fragment')),
    ('texture state disagrees', lambda t: t.startswith('random_state_texture')),
    ('fog state disagrees', lambda t: t.startswith('random_state_fog')),
    ('fragment state disagrees', lambda t: t.startswith('random_state_fragment')),
    ('raster state disagrees', lambda t: t.startswith('random_state_raster')),
    ('only the groups together disagree', lambda t: True),
]


def features(t):
    """Tags of a reduced batch's state, for sorting a class further."""
    tags = []
    if re.search(r'texgen [^\n]*:(OBJECT|EYE|SPHERE|NORMAL|REFLECTION)', t.replace('GL_', '')): tags.append('texgen')
    if re.search(r'[1-6] bitmaps', t): tags.append('bitmaps')
    m = re.search(r'accum (GL_\w+)', t)
    if m: tags.append('accum ' + m.group(1))
    if re.search(r'return 1', t): tags.append('return')
    if 'glEnable(GL_FOG)' in t: tags.append('fog')
    if 'GL_TEXTURE_CUBE_MAP' in t: tags.append('cube')
    if re.search(r'unit \d: GL_TEXTURE', t): tags.append('textured')
    if re.search(r'stencil test 1', t): tags.append('stencil')
    if re.search(r'alpha test 1', t): tags.append('alpha test')
    if re.search(r'logic op 1', t): tags.append('logic op')
    if re.search(r'lighting: ', t): tags.append('lit')
    if 'GL_POINT' in t.split('glPolygonMode')[1].split('\n')[0] if 'glPolygonMode' in t else False: tags.append('POINT face')
    if 'GL_LINE' in t.split('glPolygonMode')[1].split('\n')[0] if 'glPolygonMode' in t else False: tags.append('LINE face')
    m = re.search(r'vertices as (GL_\w+)', t)
    if m: tags.append(m.group(1))
    return tags


def main():
    logdir = sys.argv[1]
    want = sys.argv[sys.argv.index('--seeds') + 1] if '--seeds' in sys.argv else None
    runs, seeds = parse(logdir)
    for group in sorted(runs):
        rs = sorted(runs[group])
        n = sum(l - f + 1 for f, l, _ in rs)
        d = sum(x for _, _, x in rs)
        ranges = []
        for f, l, _ in rs:
            if ranges and ranges[-1][1] + 1 == f: ranges[-1][1] = l
            else: ranges.append([f, l])
        print('%s: %d seeds (%s), %d agree, %d disagree (%.2f %%)' % (
            group, n, ', '.join('%d-%d' % tuple(r) for r in ranges), n - d, d, 100.0 * d / max(n, 1)))
        buckets = defaultdict(list)
        for seed, lines in sorted(seeds[group].items()):
            t = ''.join(lines)
            name = next(c for c, test in CLASSES if test(t))
            buckets[name].append((seed, t))
        for name, items in sorted(buckets.items(), key=lambda kv: -len(kv[1])):
            tags = defaultdict(int)
            for _, t in items:
                for tag in features(t): tags[tag] += 1
            top = ', '.join('%s %d' % kv for kv in sorted(tags.items(), key=lambda kv: -kv[1])[:8])
            print('  %4d  %s  [%s]' % (len(items), name, top))
            print('        seeds %s' % ' '.join(str(s) for s, _ in items[:16]) + (' ...' if len(items) > 16 else ''))
            if want and want in name:
                for s, t in items: print(t)


if __name__ == '__main__':
    main()
