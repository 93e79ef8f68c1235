// The HUD: fps, Sim α step time (mean, p99), real-time factor, dropped time; the mind's states and Sim β;
// the SPIDAR-H link.
import type { HostStatus } from '../devices/spidar/host';
import type { MindSnapshot } from '../mind/mind';
export interface HudFigures {
  fps: number;
  stepMeanUs: number;
  stepP99Us: number;
  /** Mean wall time to draw a frame, ms, and the pixel ratio drawn at. */
  drawMeanMs: number;
  pixelRatio: number;
  realTimeFactor: number;
  droppedS: number;
  /** Wall time Sim α held for late predictions, s, over this many holds. */
  heldS: number;
  holds: number;
  score: { landed: number; landedOnYou: number; blocked: number; dodged: number };
  clock: 'real time' | 'paused' | 'manual';
  simTimeS: number;
  input: string;
}

export function formatHud(f: HudFigures): string {
  return [
    `fps ${f.fps.toFixed(0)}   clock ${f.clock}   t ${f.simTimeS.toFixed(2)} s`,
    `Sim α step ${f.stepMeanUs.toFixed(0)} µs mean, ${f.stepP99Us.toFixed(0)} µs p99   draw ${f.drawMeanMs.toFixed(1)} ms (pixel ratio ${f.pixelRatio.toFixed(2)})`,
    `real-time factor ${f.realTimeFactor.toFixed(2)}   dropped ${f.droppedS.toFixed(2)} s   held for Sim β ${f.heldS.toFixed(2)} s (${f.holds}×)`,
    `input ${f.input}`,
    `score: you landed ${f.score.landed}   VH landed ${f.score.landedOnYou}   blocked ${f.score.blocked}   dodged ${f.score.dodged}`,
  ].join('\n');
}

/** The mind's lines: the three states, whether Sim β is predicting, its look-ahead and speed, the decision contact. */
export function formatMindHud(m: MindSnapshot | undefined, enabled: boolean): string {
  if (!m || !enabled) return 'VH mind off (no reaction)';
  const d = m.decision;
  return [
    `VH body ${m.state.body}   left arm ${m.state.left}   right arm ${m.state.right}`,
    `Sim β ${m.predicting ? `predicting… (${m.contactsSoFar} contacts so far)` : 'idle'}   ` +
      `look-ahead ${(m.lastLookAheadS * 1000).toFixed(0)} ms   speed ${m.betaSpeed.toFixed(0)}× real time`,
    d
      ? `decision ${d.glyph} (VH ${d.vh}, user ${d.avatar}) at t=${d.predictedTimeS.toFixed(3)} s, ` +
        `p ${d.probability.toFixed(2)} over ${Math.max(m.fan.length, 1)} rollouts`
      : 'decision —',
  ].join('\n');
}

/** The SPIDAR-H lines: link state, STATE rate, PING/PONG round trip, FORCE rate, frame errors, clamping. */
export function formatSpidarHud(s: HostStatus): string {
  if (!s.available) return 'SPIDAR-H: no Web Serial in this browser';
  if (s.link === 'disconnected') return 'SPIDAR-H not connected';
  const rtt = s.rttMs === undefined ? '—' : `${s.rttMs.toFixed(1)} ms`;
  const first =
    `SPIDAR-H ${s.link}${s.live ? '' : ' (mouse in charge)'}   STATE ${(s.stateRateHz ?? 0).toFixed(0)} Hz   ` +
    `RTT ${rtt}   FORCE ${(s.forceRateHz ?? 0).toFixed(0)} Hz`;
  const clamped = (['right', 'left'] as const)
    .map((side) => {
      const h = s.hands?.[side];
      const why = [h?.clampedHost ? 'max force' : '', h?.clampedDevice ? 'device' : ''].filter(Boolean).join('+');
      return `${side} ${why || 'no'}${h && h.status !== 'ok' ? ` (grip ${h.status})` : ''}`;
    })
    .join(', ');
  return `${first}\n  frame errors ${s.frameErrors ?? 0} (device rx ${s.deviceRxErrors ?? 0})   watchdog trips ${s.watchdogTrips ?? 0}   clamped: ${clamped}`;
}
