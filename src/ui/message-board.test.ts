import { describe, expect, it } from 'vitest';
import { lineOf, MessageBoard } from './message-board';

const stalled = { en: 'link stalled', ja: 'リンクが止まりました' };

describe('on-page messages', () => {
  it('merge a repeat into one line with a count, and keep it for the full time after the last', () => {
    const b = new MessageBoard();
    b.add(stalled, 'error', 0, 1000);
    const e = b.add({ ...stalled }, 'error', 500, 1000);
    b.add(stalled, 'info', 600, 1000);
    expect(lineOf(e, 'en')).toBe('link stalled (×2)');
    expect(lineOf(e, 'ja')).toBe('リンクが止まりました (×2)');
    expect(b.expire(1200).map((x) => lineOf(x, 'en'))).toEqual(['link stalled (×2)', 'link stalled']);
    expect(b.expire(1600)).toEqual([]);
  });
  it('start a fresh count once the old message has expired', () => {
    const b = new MessageBoard();
    b.add(stalled, 'error', 0, 100);
    expect(b.add(stalled, 'error', 200, 100).count).toBe(1);
  });
  it('keep messages apart that differ in either language', () => {
    const b = new MessageBoard();
    b.add(stalled, 'error', 0, 100);
    expect(b.add({ en: 'link stalled', ja: '別の文' }, 'error', 10, 100).count).toBe(1);
  });
});
