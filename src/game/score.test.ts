import { describe, expect, it } from 'vitest';
import type { Role } from '../body/roles';
import type { HumanContact } from '../physics/sim';
import { Referee } from './referee';
import { punchOutcome, touchOf } from './score';

const contact = (vhRole: Role, avatarRole: Role): HumanContact => ({
  vhRole,
  avatarRole,
  pos: [0.3, 0, 1.5],
  normalForceN: 100,
  forceOnAvatarN: [0, 0, 0],
});

describe('score', () => {
  it('calls a punch landed, blocked or dodged by the VH bodies its fist touched', () => {
    expect(punchOutcome(new Set<Role>(['left_forearm', 'head']))).toBe('landed');
    expect(punchOutcome(new Set<Role>(['left_forearm']))).toBe('blocked');
    expect(punchOutcome(new Set<Role>())).toBe('dodged');
  });
  it('says what a new touch means', () => {
    expect(touchOf(contact('chest', 'right_hand'))?.kind).toBe('landed');
    expect(touchOf(contact('left_hand', 'head'))?.kind).toBe('on you');
    expect(touchOf(contact('right_forearm', 'left_hand'))?.kind).toBe('blocked');
    expect(touchOf(contact('left_forearm', 'right_forearm'))).toBeUndefined();
  });
  it('counts a VH fist on you only while that arm attacks', () => {
    expect(touchOf(contact('left_hand', 'head'), (arm) => arm === 'right')).toBeUndefined();
    expect(touchOf(contact('left_hand', 'head'), (arm) => arm === 'left')?.kind).toBe('on you');
  });
  it('counts each VH attack once, and once more if it lands however often its fist touches', () => {
    const r = new Referee();
    const touch = [contact('right_hand', 'head')];
    const attacking = (on: boolean) => r.vhAttacking((arm) => on && arm === 'right');
    for (let i = 0; i < 3; i++) {
      attacking(true);
      r.contacts(touch, []);
      attacking(true);
      r.contacts([], []);
    }
    expect(r.score).toMatchObject({ vhAttacks: 1, landedOnYou: 1 });
    attacking(false);
    r.contacts(touch, []);
    expect(r.score).toMatchObject({ vhAttacks: 1, landedOnYou: 1 });
    attacking(true);
    r.contacts([], []);
    expect(r.score).toMatchObject({ vhAttacks: 2, landedOnYou: 1 });
    r.humansReset();
    r.contacts(touch, []);
    expect(r.score.landedOnYou).toBe(1);
  });
});
