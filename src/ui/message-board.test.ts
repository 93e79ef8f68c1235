import { describe, expect, it } from 'vitest';
import { lineOf, MessageBoard } from './message-board';

describe('on-page messages', () => {
  it('merge a repeat into one line with a count, and keep it for the full time after the last', () => {
    const b = new MessageBoard();
    b.add('link stalled', 'error', 0, 1000);
    const e = b.add('link stalled', 'error', 500, 1000);
    b.add('link stalled', 'info', 600, 1000);
    expect(lineOf(e)).toBe('link stalled (×2)');
    expect(b.expire(1200).map(lineOf)).toEqual(['link stalled (×2)', 'link stalled']);
    expect(b.expire(1600)).toEqual([]);
  });
  it('start a fresh count once the old message has expired', () => {
    const b = new MessageBoard();
    b.add('diverged', 'error', 0, 100);
    expect(b.add('diverged', 'error', 200, 100).count).toBe(1);
  });
});
