import { describe, expect, it } from 'vitest';
import type { Role } from '../body/roles';
import type { HumanContact } from '../physics/sim';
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
});
