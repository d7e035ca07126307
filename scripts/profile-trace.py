#!/usr/bin/env python3
"""profile-trace.py ELF ON OFF PERIODS < qemu log (in_asm,exec,nochain)

Counts each executed instruction between the executions of the marker
functions at ON and OFF (hex addresses), symbolizes the addresses with
arm-none-eabi-addr2line (-f -i: the inline chain) and prints the
instructions per period (the count divided by PERIODS) by stage-level
function and by the innermost three frames. With PROFILE_CALLS set, also
the bl / blx instructions executed per period by call site (frames and
target; a blx through a register is a function pointer, e.g. sdf->phi);
with PROFILE_LINES=FN the instructions by source line of FN; with
PROFILE_STAGE=FN the inline chains of the instructions counted to the
stage-level function FN (what was inlined into it, and where)."""
import collections
import os
import re
import subprocess
import sys

STAGES = {
    'run_sweep', 'run_quality', 'run_boundary_mark', 'run_sweep_prep', 'run_grid', 'run_corners',
    'sweep_density', 'sweep_flip', 'sweep_move', 'sweep_gather', 'gather_vertex', 'sweep_edges',
    'rmk_smooth_step', 'act_mark_star', 'try_split', 'try_collapse', 'try_fill', 'polish_vertex',
    'legalize', 'spring_boundary_ok', 'project_candidate', 'rescue_candidate',
}


def main():
    elf, on, off, periods = sys.argv[1], int(sys.argv[2], 16), int(sys.argv[3], 16), float(sys.argv[4])
    tb_insns = {}
    execs = collections.Counter()
    cur = None
    counting = False
    trace = re.compile(r'\[[0-9a-f]+/([0-9a-f]+)/')
    for line in sys.stdin:
        if line.startswith('Trace'):
            m = trace.search(line)
            if m:
                pc = int(m.group(1), 16)
                if pc == on:
                    counting = True
                elif pc == off:
                    counting = False
                if counting:
                    execs[pc] += 1
        elif line.startswith('0x'):
            a = int(line.split(':')[0], 16)
            if cur is None:
                cur = a
                tb_insns[cur] = []
            tb_insns[cur].append(a)
        else:
            cur = None  # "IN:" or the blank line after a block
    count = collections.Counter()
    for pc, n in execs.items():
        for a in tb_insns.get(pc, []):
            count[a] += n
    addrs = sorted(count)
    out = subprocess.run(['arm-none-eabi-addr2line', '-e', elf, '-f', '-i', '-a'] +
                         ['0x%x' % a for a in addrs], capture_output=True, text=True, check=True).stdout
    frames = {}
    a = None
    for line in out.splitlines():
        if line.startswith('0x'):
            a = int(line, 16)
            frames[a] = []
        elif a is not None:
            frames[a].append(line)
    by_stage = collections.Counter()
    by_chain = collections.Counter()
    stage_of = {}
    names = {}  # each address's frames, innermost first (function names)
    for a in addrs:
        fr = names[a] = frames.get(a, ['?', '?'])[0::2]
        stage_of[a] = next((f for f in fr if f in STAGES), fr[-1])
        by_stage[stage_of[a]] += count[a]
        by_chain[' < '.join(fr[:3])] += count[a]
    total = sum(count.values())
    print('instructions per period: %.0f (%d periods)' % (total / periods, periods))
    print('\nby stage-level function:')
    for f, n in by_stage.most_common(30):
        print('%9.0f %5.1f%%  %s' % (n / periods, 100.0 * n / total, f))
    stage_only = os.environ.get('PROFILE_STAGE')
    if stage_only:
        within = collections.Counter()
        for a in addrs:
            if stage_of[a] == stage_only:
                within[' < '.join(names[a][:4])] += count[a]
        print('\ninline chains within %s:' % stage_only)
        for f, n in within.most_common(40):
            print('%9.0f  %s' % (n / periods, f))
    print('\nby inline chain (innermost first):')
    for f, n in by_chain.most_common(30):
        print('%9.0f %5.1f%%  %s' % (n / periods, 100.0 * n / total, f))

    if os.environ.get('PROFILE_CALLS'):
        dis = subprocess.run(['arm-none-eabi-objdump', '-d', elf], capture_output=True, text=True, check=True).stdout
        calls = {}
        for line in dis.splitlines():
            m = re.match(r'\s*([0-9a-f]+):\s+(?:[0-9a-f]{4}\s?){1,2}\s+(blx?)\s+(.*)', line)
            if m:
                calls[int(m.group(1), 16)] = m.group(3).strip()
        rows = [(count[a], a) for a in calls if count.get(a, 0) > 0]
        rows.sort(reverse=True)
        print('\ncalls (count per period, caller frames, target):')
        for n, a in rows[:60]:
            fr = frames.get(a, ['?', '?'])
            print('%9.1f  %s  %s' % (n / periods, ' < '.join(fr[0::2][:3]) + ' @' + fr[1].rsplit('/', 1)[-1], calls[a]))
    fn = os.environ.get('PROFILE_LINES')
    if fn:
        by_line = collections.Counter()
        for a in addrs:
            fr = frames.get(a, ['?', '?'])
            if fr[0] == fn:
                by_line[fr[1].rsplit('/', 1)[-1]] += count[a]
        print('\nby source line of %s:' % fn)
        for f, n in sorted(by_line.items(), key=lambda x: (x[0].split(':')[0], int(x[0].split(':')[1].split()[0]) if x[0].split(':')[1].split()[0].isdigit() else 0)):
            if n / periods >= 100:
                print('%9.0f %5.1f%%  %s' % (n / periods, 100.0 * n / total, f))


if __name__ == '__main__':
    main()
