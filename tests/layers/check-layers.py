#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Checks that the includes inside lib/ go only down its layers.

    check-layers.py LIBDIR [--expect TEXT]

LIBDIR/LAYERS names the layers, lowest first; each is a folder of LIBDIR.
Every C/C++ file of LIBDIR sits in one of them, and names the library's
own headers by folder (`#include "search/scratch.hpp"`). It fails on an
include of a higher layer, and on includes that close a cycle between
modules (foo.hpp and foo.cpp are one module), within a layer or across.
An include naming no file of LIBDIR (rsr.h, generated headers) is outside
the check. Exits 0 when the tree keeps the rules, 1 with each breach
printed otherwise. With --expect (the check's own tests, on trees made to
break it), exits 0 only when some breach printed contains TEXT.
"""
import os
import re
import sys

SOURCES = ('.c', '.cpp', '.h', '.hpp')
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def read_layers(lib):
    layers = []
    with open(os.path.join(lib, 'LAYERS')) as f:
        for line in f:
            name = line.split('#', 1)[0].strip()
            if name:
                layers.append(name)
    return layers


def module_of(rel):
    return os.path.splitext(rel)[0]


def strongly_connected(graph):
    """The strongly connected components of graph (a dict of sets) that
    hold more than one node: each one is a knot of cycles."""
    index, low, on_stack, stack, found = {}, {}, set(), [], []

    def visit(n):
        index[n] = low[n] = len(index)
        stack.append(n)
        on_stack.add(n)
        for m in sorted(graph[n]):
            if m not in index:
                visit(m)
                low[n] = min(low[n], low[m])
            elif m in on_stack:
                low[n] = min(low[n], index[m])
        if low[n] == index[n]:
            component = []
            while True:
                m = stack.pop()
                on_stack.discard(m)
                component.append(m)
                if m == n:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for n in sorted(graph):
        if n not in index:
            visit(n)
    return found


def cycle_in(graph, component):
    """A cycle through the first node of component, within it."""
    inside = set(component)
    start = component[0]
    paths = {start: [start]}
    todo = [start]
    while todo:
        n = todo.pop(0)
        for m in sorted(graph[n] & inside):
            if m == start:
                return paths[n] + [start]
            if m not in paths:
                paths[m] = paths[n] + [m]
                todo.append(m)
    return component


def main():
    args = sys.argv[1:]
    expect = None
    if len(args) == 3 and args[1] == '--expect':
        expect = args[2]
    elif len(args) != 1:
        sys.exit(__doc__)
    lib = args[0]
    layers = read_layers(lib)
    rank = {name: i for i, name in enumerate(layers)}
    errors = []
    graph = {}  # module -> modules it includes
    where = {}  # (module, module) -> the first include that makes the edge
    for dirpath, dirs, names in os.walk(lib):
        dirs.sort()
        for name in sorted(names):
            if not name.endswith(SOURCES):
                continue
            path = os.path.join(dirpath, name)
            rel = os.path.relpath(path, lib).replace(os.sep, '/')
            parts = rel.split('/')
            if len(parts) != 2 or parts[0] not in rank:
                errors.append('%s: not in a layer folder (lib/LAYERS: %s)' % (rel, ', '.join(layers)))
                continue
            mine = module_of(rel)
            graph.setdefault(mine, set())
            with open(path, encoding='utf-8') as f:
                for lineno, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    target = m.group(1)
                    at = '%s:%d: #include "%s"' % (rel, lineno, target)
                    head = target.split('/')[0]
                    if head not in rank:
                        # Not a layer: fine unless it names a file of lib/
                        # without its folder.
                        if os.path.exists(os.path.join(lib, target)) or \
                                os.path.exists(os.path.join(dirpath, target)):
                            errors.append(at + ': name it by its layer folder')
                        continue
                    if not os.path.isfile(os.path.join(lib, target)):
                        errors.append(at + ': no such file in lib/')
                        continue
                    if rank[head] > rank[parts[0]]:
                        errors.append(at + ': goes up from layer %s to layer %s' % (parts[0], head))
                    other = module_of(target)
                    if other != mine:
                        graph[mine].add(other)
                        graph.setdefault(other, set())
                        where.setdefault((mine, other), at)
    for component in strongly_connected(graph):
        cycle = cycle_in(graph, component)
        errors.append('a cycle of includes: ' + ' -> '.join(cycle))
        for a, b in zip(cycle, cycle[1:]):
            errors.append('  ' + where[(a, b)])
    for e in errors:
        print(e)
    if expect is not None:
        caught = any(expect in e for e in errors)
        print('expected a breach with "%s": %s' % (expect, 'caught' if caught else 'missed'))
        return 0 if caught else 1
    if errors:
        return 1
    print('lib/: %d modules, includes only down %s' % (len(graph), ' < '.join(layers)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
