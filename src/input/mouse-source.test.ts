import { describe, expect, it } from 'vitest';
import { MOUSE_HAND_MIN_MOVE_S, MOUSE_HAND_PEAK_SPEED_MPS, MouseSource } from './mouse-source';
import { punchTarget, type Punch } from './punch';

const geometry = {
  avatarX: 0.75,
  vhX: 0,
  shoulders: {
    left: [0.75, -0.2, 1.33] as [number, number, number],
    right: [0.75, 0.2, 1.33] as [number, number, number],
  },
  reachM: 0.6,
  guardHands: {
    left: [0.5, -0.15, 1.3] as [number, number, number],
    right: [0.5, 0.15, 1.3] as [number, number, number],
  },
};
let now = 0;
/** The hand's target once its move to the pointer's point (starting now) has ended. */
function settled(m: MouseSource, hand: 'left' | 'right') {
  m.update(now);
  now += 5;
  m.update(now);
  return m.handTarget(hand, now);
}
/** A mouse source whose settings are held here, as the page's settings hold them. */
function mouse(activeHand: 'left' | 'right', mouseDepthM: number) {
  const prefs = { activeHand, mouseDepthM };
  return { m: new MouseSource(geometry, () => prefs), prefs };
}
/** The hand's target at t, after the step at t began. */
function at(m: MouseSource, t: number) {
  m.update(t);
  return m.handTarget('right', t)!;
}

describe('mouse source', () => {
  it('finds the point under the pointer at the VH distance, within the arm reach', () => {
    const { m } = mouse('right', 0.3);
    const p = m.vhDistancePoint([1.2, 0.2, 1.33], [-1, 0, 0])!;
    // Straight ahead of the right shoulder: 0.75 m away, beyond the 0.6 m reach, so held at the reach.
    expect(p[0]).toBeCloseTo(0.15, 9);
    expect(p[1]).toBeCloseTo(0.2, 9);
    expect(m.vhDistancePoint([1.2, 0.2, 1.33], [1, 0, 0])).toBeUndefined();
  });

  it('puts the active hand where the pointer ray meets the plane in front of the avatar', () => {
    const { m } = mouse('right', 0.3);
    m.pointerMoved([1.2, 0.1, 1.5], [-1, 0, 0]);
    const [x, y, z] = settled(m, 'right')!.pos;
    expect(x).toBeCloseTo(0.45, 12);
    expect([y, z]).toEqual([0.1, 1.5]);
    expect(settled(m, 'left')).toBeUndefined();
  });
  it('keeps the target within the arm’s reach and moves the plane with the wheel', () => {
    const { m, prefs } = mouse('right', 0.3);
    m.pointerMoved([1.2, 3, 1.5], [-1, 0, 0]);
    const p = settled(m, 'right')!.pos;
    expect(Math.hypot(p[0] - 0.75, p[1] - 0.2, p[2] - 1.33)).toBeCloseTo(0.6, 9);
    m.pointerMoved([1.2, 0.2, 1.33], [-1, 0, 0]);
    expect(m.depthAfter(0.1)).toBeCloseTo(0.4, 12);
    prefs.mouseDepthM = m.depthAfter(0.1);
    m.depthChanged();
    expect(settled(m, 'right')!.pos[0]).toBeCloseTo(0.35, 12);
    expect(m.depthAfter(5)).toBe(0.8);
  });
  it('moves the hand to a new point as an arm would: from its guard, then from where it is, without a jump', () => {
    const { m } = mouse('right', 0.3);
    m.pointerMoved([1.2, 0.15, 1.6], [-1, 0, 0]);
    const start = at(m, 1);
    expect(start.pos).toEqual(geometry.guardHands.right);
    const moveS = Math.max(MOUSE_HAND_MIN_MOVE_S, (1.875 * Math.hypot(0.05, 0.3)) / MOUSE_HAND_PEAK_SPEED_MPS);
    const mid = at(m, 1 + moveS / 2);
    expect(Math.hypot(...mid.vel)).toBeCloseTo(MOUSE_HAND_PEAK_SPEED_MPS, 6);
    m.pointerMoved([1.2, 0.15, 1.4], [-1, 0, 0]);
    // The new move starts where the hand was.
    expect(at(m, 1 + moveS / 2).pos).toEqual(mid.pos);
    const end = at(m, 2).pos;
    expect(end.map((x) => +x.toFixed(12))).toEqual([0.45, 0.15, 1.4]);
  });
  it('switches hands and ignores rays that never reach the plane', () => {
    const { m, prefs } = mouse('right', 0.3);
    expect(m.otherHand()).toBe('left');
    prefs.activeHand = m.otherHand();
    m.pointerMoved([1.2, 0, 1.5], [1, 0, 0]);
    expect(settled(m, 'left')).toBeUndefined();
  });
});

describe('scripted punch', () => {
  const p: Punch = {
    hand: 'left',
    from: [0.5, 0, 1.3],
    target: [0.1, 0, 1.5],
    home: [0.45, 0, 1.3],
    startS: 1,
    durationS: 0.2,
    returnS: 0.3,
  };
  it('arrives at the target at start + duration, returns home, then ends', () => {
    expect(punchTarget(p, 1)!.pos).toEqual([0.5, 0, 1.3]);
    expect(punchTarget(p, 1.2)!.pos.map((x) => +x.toFixed(12))).toEqual([0.1, 0, 1.5]);
    expect(punchTarget(p, 1.5)!.pos.map((x) => +x.toFixed(12))).toEqual([0.45, 0, 1.3]);
    expect(punchTarget(p, 1.51)).toBeUndefined();
    expect(punchTarget(p, 0.9)).toBeUndefined();
  });
});
