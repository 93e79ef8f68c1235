// Which body pairs of the two humans touched over a run of steps: first contact time and peak normal force.
import type { Role } from '../body/roles';
import type { HumanContact } from './sim';

export interface TouchedPair {
  vh: Role;
  avatar: Role;
  firstContactS: number;
  peakNormalForceN: number;
}

export class ContactLog {
  private readonly pairs = new Map<string, TouchedPair>();

  record(timeS: number, contacts: readonly HumanContact[]): void {
    for (const c of contacts) {
      const key = `${c.vhRole}|${c.avatarRole}`;
      const seen = this.pairs.get(key);
      if (seen) seen.peakNormalForceN = Math.max(seen.peakNormalForceN, c.normalForceN);
      else
        this.pairs.set(key, {
          vh: c.vhRole,
          avatar: c.avatarRole,
          firstContactS: timeS,
          peakNormalForceN: c.normalForceN,
        });
    }
  }

  clear(): void {
    this.pairs.clear();
  }

  /** Pairs in order of first contact. */
  touched(): TouchedPair[] {
    return [...this.pairs.values()].sort((a, b) => a.firstContactS - b.firstContactS).map((p) => ({ ...p }));
  }
}
