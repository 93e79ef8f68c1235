// The force path of one driver: Sim α's contacts → the haptic force on each hand (haptic-force.ts), faded by the
// stale-force scale, → the device frame, due at the set FORCE rate in simulated time; and the contact-onset probe.
import type { Side } from '../../body/roles';
import { RateMeter } from '../../math/rate-meter';
import { norm, scale, type Vec3 } from '../../math/vec';
import { forceToDevice, type Calibration } from './calibration';
import { hapticForces, type ContactForce, type HapticForce } from './haptic-force';

const ZERO: Vec3 = [0, 0, 0];

/** Both hands' forces times k, clamped to 0…1 so a scale can only weaken a force that is already within the limit. */
export function scaleHaptic(h: Record<Side, HapticForce>, k: number): Record<Side, HapticForce> {
  const f = Math.min(1, Math.max(0, Number.isFinite(k) ? k : 0));
  if (f === 1) return h;
  return {
    right: { forceN: scale(h.right.forceN, f), clamped: h.right.clamped },
    left: { forceN: scale(h.left.forceN, f), clamped: h.left.clamped },
  };
}

export class ForceStream {
  /** The haptic force last asked for, world frame. */
  haptic: Record<Side, HapticForce> = {
    left: { forceN: ZERO, clamped: false },
    right: { forceN: ZERO, clamped: false },
  };
  /** performance.now() of the first FORCE with a haptic force after one without (latency probe). */
  contactOnsetWallMs: number | undefined;
  private readonly rate = new RateMeter();
  private stepMs = 0;
  private nextForceMs = 0;
  private hadForce = false;

  /** Simulated time moves on by dtMs; whether a FORCE is due. */
  advance(dtMs: number): boolean {
    this.stepMs += dtMs;
    return this.stepMs >= this.nextForceMs;
  }

  /** The FORCE now due, device frame [right, left], from this step's contacts; forceScale (0…1) fades it. */
  next(
    contacts: readonly ContactForce[],
    cal: Calibration,
    maxForceN: number,
    forceRateHz: number,
    forceScale: number,
  ): [Vec3, Vec3] {
    // The FORCE stream follows simulated time, so its rate holds whatever the frame rate.
    this.nextForceMs = Math.max(this.nextForceMs + 1000 / forceRateHz, this.stepMs);
    this.haptic = scaleHaptic(hapticForces(contacts, maxForceN), forceScale);
    const any = norm(this.haptic.right.forceN) > 0 || norm(this.haptic.left.forceN) > 0;
    if (any && !this.hadForce) this.contactOnsetWallMs = performance.now();
    this.hadForce = any;
    return [forceToDevice(cal, this.haptic.right.forceN), forceToDevice(cal, this.haptic.left.forceN)];
  }

  /** The session sent the FORCE at host time nowMs. */
  sent(nowMs: number): void {
    this.rate.add(nowMs, 1);
  }

  /** FORCE sent per second. */
  rateHz(): number {
    return this.rate.rate();
  }
}
