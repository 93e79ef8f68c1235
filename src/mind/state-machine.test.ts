import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { Pattern } from './classify';
import { transition, type ActionEvent, type ActionState } from './state-machine';

interface Row {
  n: number;
  from: ActionState;
  event: string;
  to: ActionState;
}

function rows(): Row[] {
  const text = readFileSync(new URL('../../docs/state-machine.md', import.meta.url), 'utf8');
  return text
    .split('\n')
    .filter((l) => /^\| \d+ \|/.test(l))
    .map((l) => {
      const c = l
        .split('|')
        .slice(1, -1)
        .map((x) => x.trim());
      return {
        n: Number(c[0]),
        from: { body: c[1], left: c[2], right: c[3] } as ActionState,
        event: c[4],
        to: { body: c[5], left: c[6], right: c[7] } as ActionState,
      };
    });
}

function events(text: string): ActionEvent[] {
  const pref = /^① \(better placed: (left|right)\)$/.exec(text);
  if (pref) return [{ kind: 'decision', pattern: 1, preferredGuard: pref[1] as 'left' | 'right' }];
  if (text === '② / ③ / ④ / ⑤')
    return ([2, 3, 4, 5] as Pattern[]).flatMap((pattern) =>
      (['left', 'right'] as const).map((preferredGuard) => ({ kind: 'decision', pattern, preferredGuard })),
    );
  const done = /^(body|left|right) reach done$/.exec(text);
  if (done) return [{ kind: 'done', part: done[1] as 'body' | 'left' | 'right' }];
  const attack = /^(left|right) attack starts$/.exec(text);
  if (attack) return [{ kind: 'attack', arm: attack[1] as 'left' | 'right' }];
  if (text === 'threat over') return [{ kind: 'over' }];
  const block = /^③ on the (left|right) arm$/.exec(text);
  if (block) {
    const blockArm = block[1] as 'left' | 'right';
    return (['left', 'right'] as const).map((preferredGuard) => ({
      kind: 'decision',
      pattern: 3,
      preferredGuard,
      blockArm,
    }));
  }
  throw new Error(`unknown event in docs/state-machine.md: ${text}`);
}

describe('state machines (docs/state-machine.md)', () => {
  const table = rows();
  it('has every reachable state under every event', () => {
    expect(table).toHaveLength(176);
    const states = new Set(table.map((r) => JSON.stringify(r.from)));
    expect(states.size).toBe(16);
    for (const r of table) expect(r.from.left === 'attack' && r.from.right === 'attack').toBe(false);
  });
  it.each(rows().map((r) => [r.n, r]))('row %i', (_n, r) => {
    for (const e of events(r.event))
      expect(transition(r.from, e), `${JSON.stringify(r.from)} + ${r.event}`).toEqual(r.to);
  });
  it('never lets both arms attack', () => {
    for (const r of table) expect(r.to.left === 'attack' && r.to.right === 'attack').toBe(false);
  });
  it('holds the paper’s example', () => {
    expect(
      transition(
        { body: 'wait', left: 'wait', right: 'attack' },
        { kind: 'decision', pattern: 1, preferredGuard: 'right' },
      ),
    ).toEqual({ body: 'dodge', left: 'guard', right: 'wait' });
  });
});
