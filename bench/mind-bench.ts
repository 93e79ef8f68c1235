// Benchmarks of the predictive action model, shared by Node and Chromium (figures are printed, never asserted):
// Sim β speed and accuracy per Δt1, the extrapolation error, the whole-system step during prediction, the
// decision latency, and the share of punches that land with and without reactive motion.
import { runLive } from './landing-bench';
import { SimAlpha } from '../src/game/sim-alpha';
import { DEFAULT_SCENE, type SceneOptions } from '../src/body/mjcf';
import { durationForPeakSpeed } from '../src/math/min-jerk';
import { dist, type Vec3 } from '../src/math/vec';
import type { Mujoco } from '../src/physics/load-mujoco';
import { evalHandFit, fitHand, HandHistory } from '../src/mind/extrapolate';
import { Mind } from '../src/mind/mind';
import { DEFAULT_MIND_PARAMS, type MindParams } from '../src/mind/params';
import { LocalPredictor, type Predictor } from '../src/mind/predictor';
import { seededRandom } from '../src/math/random';
import { runRollout } from '../src/mind/sim-beta';
import { World } from '../src/world/world';
import { regionPoint } from '../src/study/record';
import { eventLoopYielder } from './yield';
import { simBetaScene } from '../src/mind/sim-beta-scene';

export const ATTACKS = (['head', 'chest'] as const).flatMap((region) =>
  (['left', 'right'] as const).flatMap((side) => (['left', 'right'] as const).map((hand) => ({ region, side, hand }))),
);
export type Attack = (typeof ATTACKS)[number];

/** The point of a region the punch aims at (the study's, as in e2e/mind.spec.ts), jittered by ±jitter per axis. */
export function attackPoint(w: SimAlpha, a: Attack, jitter: () => number): Vec3 {
  return regionPoint(w, a.region, a.side, jitter);
}

const SETTLE_STEPS = 300;

export interface BetaFigure {
  dt1Ms: number;
  horizonS: number;
  wallMs: number;
  speed: number;
  /** Largest predicted-vs-Sim α body position error over the horizon (same controls), m. */
  trajectoryErrorM: number;
  /** Predicted minus actual first head contact of a landing punch, ms. */
  contactTimeErrorMs: number;
}

/** Sim β over a 0.5 s horizon from a punching state, per Δt1; accuracy against Sim α itself at Δt0 = 1 ms. */
export function benchSimBeta(
  mj: Mujoco,
  dt1sMs: number[],
  horizonS = 0.5,
  scene: SceneOptions = DEFAULT_SCENE,
): BetaFigure[] {
  const out: BetaFigure[] = [];
  for (const dt1Ms of dt1sMs) {
    const beta = new World(mj, simBetaScene(scene, dt1Ms / 1000));
    const shortOf = new SimAlpha(mj, scene);
    shortOf.run(SETTLE_STEPS);
    const head = shortOf.bodyPos('vh', 'head');
    const punch = shortOf.punch({
      hand: 'left',
      target: [head[0] + 0.25, head[1] + 0.1, head[2] - 0.05],
      duration: 0.3,
    });
    const record = [
      { human: 'avatar' as const, role: 'left_hand' as const },
      { human: 'vh' as const, role: 'head' as const },
    ];
    const req = {
      id: 1,
      state: shortOf.getState(),
      realTimeS: shortOf.time,
      vhReaches: [],
      handPlans: {
        left: { kind: 'punch' as const, punch, home: shortOf.guardHands.avatar.left },
        right: { kind: 'hold' as const, pos: shortOf.guardHands.avatar.right },
      },
      horizonS,
      mediumWindowS: 10,
      record,
    };
    runRollout(beta, req);
    const t0 = performance.now();
    const r = runRollout(beta, req);
    const wallMs = performance.now() - t0;
    let worst = 0;
    const stride = Math.round(dt1Ms);
    for (let i = 0; i < r.steps; i++) {
      shortOf.run(stride);
      const a = [...shortOf.bodyPos('avatar', 'left_hand'), ...shortOf.bodyPos('vh', 'head')];
      a.forEach((x, k) => (worst = Math.max(worst, Math.abs(x - r.trajectory![i][k]))));
    }
    const landing = new SimAlpha(mj, scene);
    landing.run(SETTLE_STEPS);
    const h2 = landing.bodyPos('vh', 'head');
    const p2 = landing.punch({ hand: 'right', target: [h2[0] + 0.05, h2[1], h2[2]], duration: 0.3 });
    const pr = runRollout(beta, {
      id: 2,
      state: landing.getState(),
      realTimeS: landing.time,
      vhReaches: [],
      handPlans: {
        right: { kind: 'punch', punch: p2, home: landing.guardHands.avatar.right },
        left: { kind: 'hold', pos: landing.guardHands.avatar.left },
      },
      horizonS,
      mediumWindowS: 0.15,
    });
    const predicted =
      pr.contacts.find((c) => c.vhRole === 'head' && c.userRole === 'right_hand')?.predictedTimeS ?? NaN;
    const actual = landing.run(500).find((p) => p.vh === 'head' && p.avatar === 'right_hand')?.firstContactS ?? NaN;
    out.push({
      dt1Ms,
      horizonS,
      wallMs,
      speed: r.lookAheadS / (wallMs / 1000),
      trajectoryErrorM: worst,
      contactTimeErrorMs: (predicted - actual) * 1000,
    });
    beta.dispose();
    shortOf.dispose();
    landing.dispose();
  }
  return out;
}

export interface ExtrapolationFigure {
  peakSpeedMps: number;
  aheadMs: number;
  meanErrorM: number;
  maxErrorM: number;
  samples: number;
}

/** Fit of the avatar's real hand in Sim α during minimum-jerk punches vs where it really is 100/200 ms later. */
export function benchExtrapolation(mj: Mujoco, params: MindParams = DEFAULT_MIND_PARAMS): ExtrapolationFigure[] {
  const out: ExtrapolationFigure[] = [];
  for (const peakSpeedMps of [2, 4, 6]) {
    const errs: Record<number, number[]> = { 100: [], 200: [] };
    for (const a of ATTACKS) {
      const w = new SimAlpha(mj, DEFAULT_SCENE);
      w.run(SETTLE_STEPS);
      const target = attackPoint(w, a, () => 0);
      const from = w.bodyPos('avatar', `${a.hand}_hand`);
      const T = durationForPeakSpeed(dist(from, target), peakSpeedMps);
      w.punch({ hand: a.hand, target, duration: T });
      const hist = new HandHistory(params.fitSamples, params.fitSampleIntervalS);
      const track: Vec3[] = [];
      const fits: { step: number; fit: ReturnType<typeof fitHand> }[] = [];
      for (let s = 0; s < Math.round(T * 1000) + 200; s++) {
        const p = w.bodyPos('avatar', `${a.hand}_hand`);
        track.push(p);
        hist.offer(w.time, p);
        // Fits taken while the hand is on its way out (the part a prediction uses), every 10 ms.
        if (hist.full && s % 10 === 0 && s < T * 1000)
          fits.push({ step: s, fit: fitHand(hist.newestFirst(), params.fitDegree) });
        w.tick();
      }
      for (const { step, fit } of fits) {
        for (const ahead of [100, 200]) {
          const actual = track[step + ahead];
          if (actual) errs[ahead].push(dist(evalHandFit(fit, fit.t0 + ahead / 1000).pos, actual));
        }
      }
      w.dispose();
    }
    for (const ahead of [100, 200]) {
      const e = errs[ahead];
      out.push({
        peakSpeedMps,
        aheadMs: ahead,
        meanErrorM: e.reduce((s, x) => s + x, 0) / e.length,
        maxErrorM: Math.max(...e),
        samples: e.length,
      });
    }
  }
  return out;
}

export interface EpisodeOutcome {
  landed: boolean;
  predictedHigh: boolean;
  /** Wall ms per Sim α step over the episode, whole system (Sim α + mind + in-process Sim β). */
  stepMs: number;
  /** Wall ms from the trigger to the chosen reaction, for episodes with a ① decision. */
  decisionLatencyMs?: number;
}

/** One attack: settle, punch at the region with a given peak speed, 600 steps. */
export function runEpisode(
  mj: Mujoco,
  predictor: Predictor,
  a: Attack,
  peakSpeedMps: number,
  seed: number,
  reactive: boolean,
  params: MindParams = DEFAULT_MIND_PARAMS,
): EpisodeOutcome {
  const w = new SimAlpha(mj, DEFAULT_SCENE);
  const random = seededRandom(seed);
  w.mind = new Mind({ ...params, predictionEnabled: reactive, spontaneousAttacks: false }, predictor, random, true);
  w.run(SETTLE_STEPS);
  const target = attackPoint(w, a, () => (random() * 2 - 1) * 0.02);
  const from = w.bodyPos('avatar', `${a.hand}_hand`);
  w.punch({ hand: a.hand, target, duration: durationForPeakSpeed(dist(from, target), peakSpeedMps) });
  const t0 = performance.now();
  const steps = 600;
  const pairs = w.run(steps);
  const stepMs = (performance.now() - t0) / steps;
  const events = w.mind.events();
  const high = events.some((e) => e.kind === 'decision' && e.pattern === 1);
  const latency = high ? w.mind.lastDecisionLatencyMs : undefined;
  w.dispose();
  return {
    landed: pairs.some((p) => (p.vh === 'head' || p.vh === 'chest') && p.avatar === `${a.hand}_hand`),
    predictedHigh: high,
    stepMs,
    decisionLatencyMs: latency,
  };
}

export interface LandingFigure {
  peakSpeedMps: number;
  reactive: boolean;
  punches: number;
  landed: number;
  predictedHigh: number;
  meanStepMs: number;
  meanDecisionLatencyMs: number;
}

/** 8 attacks × variations × 3 speeds, with and without reactive motion. */
export function benchLanding(
  mj: Mujoco,
  variations: number,
  params: MindParams = DEFAULT_MIND_PARAMS,
): LandingFigure[] {
  const predictor = new LocalPredictor(mj, simBetaScene(DEFAULT_SCENE));
  const out: LandingFigure[] = [];
  for (const peakSpeedMps of [2, 4, 6]) {
    for (const reactive of [true, false]) {
      const eps: EpisodeOutcome[] = [];
      for (const a of ATTACKS)
        for (let v = 0; v < variations; v++)
          eps.push(runEpisode(mj, predictor, a, peakSpeedMps, 1000 * v + 17, reactive, params));
      const lat = eps.flatMap((e) => (e.decisionLatencyMs === undefined ? [] : [e.decisionLatencyMs]));
      out.push({
        peakSpeedMps,
        reactive,
        punches: eps.length,
        landed: eps.filter((e) => e.landed).length,
        predictedHigh: eps.filter((e) => e.predictedHigh).length,
        meanStepMs: eps.reduce((s, e) => s + e.stepMs, 0) / eps.length,
        meanDecisionLatencyMs: lat.length ? lat.reduce((s, x) => s + x, 0) / lat.length : NaN,
      });
    }
  }
  predictor.dispose();
  return out;
}

export interface LiveFigure {
  attacks: number;
  /** Wall time of a Sim α step (settling included), mean and the attacks' mean p99, ms. */
  meanStepMs: number;
  p99StepMs: number;
  /** Wall time from the attack onset to the first reaction (worker round trip included), ms. */
  meanDecisionLatencyMs: number;
  p95DecisionLatencyMs: number;
  maxDecisionLatencyMs: number;
  /** The same in Sim α time (the hold for a late prediction keeps it near predictionLatencyS), ms. */
  meanDecisionLatencySimMs: number;
  maxDecisionLatencySimMs: number;
  /** Wall time Sim α held for late predictions, per attack, ms. */
  meanHeldMs: number;
  landed: number;
}

/**
 * The page's real arrangement: Sim β in a Web Worker, results used when they arrive, Sim α stepped in real time
 * by the page's own loop (runLive: the hold for a late prediction included).
 */
export async function benchLive(mj: Mujoco, predictor: Predictor, peakSpeedMps: number): Promise<LiveFigure> {
  const yieldNow = eventLoopYielder();
  const steps: number[] = [];
  const p99s: number[] = [];
  const latencies: number[] = [];
  const simLatencies: number[] = [];
  let landed = 0;
  let heldMs = 0;
  for (const a of ATTACKS) {
    const w = new SimAlpha(mj, DEFAULT_SCENE);
    w.mind = new Mind({ ...DEFAULT_MIND_PARAMS, spontaneousAttacks: false }, predictor, seededRandom(5), false);
    w.run(SETTLE_STEPS);
    const target = attackPoint(w, a, () => 0);
    w.punch({
      hand: a.hand,
      target,
      duration: durationForPeakSpeed(dist(w.bodyPos('avatar', `${a.hand}_hand`), target), peakSpeedMps),
    });
    heldMs += (await runLive(w, 600, yieldNow)).heldS * 1000;
    const st = w.stepMicros.summary();
    steps.push(st.mean / 1000);
    p99s.push(st.p99 / 1000);
    const hit = w.touchedSinceReset
      .touched()
      .some((p) => (p.vh === 'head' || p.vh === 'chest') && p.avatar === `${a.hand}_hand`);
    if (w.mind.events().some((e) => e.kind === 'reaction')) {
      latencies.push(w.mind.lastDecisionLatencyMs);
      simLatencies.push(w.mind.lastDecisionLatencyS * 1000);
    }
    if (hit) landed++;
    w.dispose();
  }
  const mean = (xs: number[]) => (xs.length ? xs.reduce((s, x) => s + x, 0) / xs.length : NaN);
  const percentile = (xs: number[], q: number) => [...xs].sort((x, y) => x - y)[Math.floor(q * (xs.length - 1))] ?? NaN;
  return {
    attacks: ATTACKS.length,
    meanStepMs: mean(steps),
    p99StepMs: mean(p99s),
    meanDecisionLatencyMs: mean(latencies),
    p95DecisionLatencyMs: percentile(latencies, 0.95),
    maxDecisionLatencyMs: latencies.length ? Math.max(...latencies) : NaN,
    meanDecisionLatencySimMs: mean(simLatencies),
    maxDecisionLatencySimMs: simLatencies.length ? Math.max(...simLatencies) : NaN,
    meanHeldMs: heldMs / ATTACKS.length,
    landed,
  };
}
