// The haptic worker sends FORCE on its own beat from the latest force the page posted after its Sim α steps. When
// the page stops posting (its main thread is stalled, or Sim α is paused) that force grows stale: it is kept as it
// is for STALE_FORCE_HOLD_MS (a page at 20 fps posts every 50 ms or sooner, so a normal frame never fades it), then
// faded linearly to zero at STALE_FORCE_ZERO_MS. FORCE and PING keep coming meanwhile, so the device's watchdog
// stays fed and the wires stay at their commanded (finally t_min-only) tensions instead of tripping.

/** A force the page has not updated for this long is still sent as it is, ms. */
export const STALE_FORCE_HOLD_MS = 50;
/** …and it has faded linearly to zero this long after the page's last update, ms. */
export const STALE_FORCE_ZERO_MS = 100;

/** The share (0…1) of the page's last force to send, ageMs after the page posted it. */
export function staleForceScale(ageMs: number): number {
  if (!(ageMs > STALE_FORCE_HOLD_MS)) return Number.isNaN(ageMs) ? 0 : 1;
  if (ageMs >= STALE_FORCE_ZERO_MS) return 0;
  return (STALE_FORCE_ZERO_MS - ageMs) / (STALE_FORCE_ZERO_MS - STALE_FORCE_HOLD_MS);
}
