// The session's latency probes: the PING/PONG round trip, and how long the device takes to accept a FORCE (host
// time from sending it to the first STATE that names its seq as the last one accepted).

export class LatencyProbes {
  rttMs: number | undefined;
  /** Host time from sending a FORCE to the first STATE that names it as accepted, ms. */
  forceAcceptMs: number | undefined;
  private lastPingMs = -Infinity;
  private ping: { token: number; sentMs: number } | undefined;
  /** When the FORCE of each seq went out, ms; NaN once accepted (or never sent). */
  private readonly forceSentMs = new Float64Array(256).fill(NaN);
  private lastAcceptedSeq = -1;

  /** The token of the PING to send now, if one is due (every intervalMs); seq is the one it goes out with. */
  pingDue(nowMs: number, intervalMs: number, seq: number): number | undefined {
    if (nowMs - this.lastPingMs < intervalMs) return undefined;
    this.lastPingMs = nowMs;
    const token = (Math.floor(nowMs * 1000) ^ seq) >>> 0;
    this.ping = { token, sentMs: nowMs };
    return token;
  }

  pong(token: number, nowMs: number): void {
    if (this.ping && token === this.ping.token) {
      this.rttMs = nowMs - this.ping.sentMs;
      this.ping = undefined;
    }
  }

  forceSent(seq: number, nowMs: number): void {
    this.forceSentMs[seq] = nowMs;
  }

  /** A STATE's last_force_seq: the first STATE to name a FORCE times it. */
  forceAccepted(seq: number, nowMs: number): void {
    if (seq === this.lastAcceptedSeq) return;
    this.lastAcceptedSeq = seq;
    const sent = this.forceSentMs[seq];
    if (Number.isFinite(sent)) this.forceAcceptMs = nowMs - sent;
    this.forceSentMs[seq] = NaN;
  }
}
