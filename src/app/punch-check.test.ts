import { describe, expect, it } from 'vitest';
import { checkPunch } from './punch-check';

const good = { hand: 'right', target: [0.1, 0, 1.5] };

describe('rvh.punch input check', () => {
  it('passes a good punch through', () => {
    expect(() => checkPunch(good)).not.toThrow();
    expect(() => checkPunch({ ...good, duration: 0.3, shape: 'hook', bendShare: 0.4 })).not.toThrow();
  });
  it('names the field and what it got', () => {
    expect(() => checkPunch({ ...good, target: [0, 0] })).toThrow(/target must be \[x, y, z\].*got \[0,0\]/);
    expect(() => checkPunch({ ...good, target: 'head' })).toThrow(/target must be \[x, y, z\].*got "head"/);
    expect(() => checkPunch({ ...good, target: [0, NaN, 1] })).toThrow(/target must be/);
    expect(() => checkPunch({ ...good, target: [1e300, 0, 1] })).toThrow(/outside the scene/);
    expect(() => checkPunch({ ...good, duration: '0.3' })).toThrow(
      /duration \(s\) must be a number in \(0, 5\], got "0.3"/,
    );
    expect(() => checkPunch({ ...good, duration: Infinity })).toThrow(/duration/);
    expect(() => checkPunch({ ...good, peakSpeedMps: 0 })).toThrow(/peakSpeedMps/);
    expect(() => checkPunch({ ...good, hand: 'both' })).toThrow(/hand must be "left" or "right", got "both"/);
    expect(() => checkPunch({ ...good, shape: 'jab' })).toThrow(/shape/);
    expect(() => checkPunch({ ...good, retarget: { atShare: 0.5, target: [0, 0, 9] } })).toThrow(/retarget.target/);
    expect(() => checkPunch(null)).toThrow(/needs an object, got null/);
  });
});
