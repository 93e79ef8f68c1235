// Messages between the page and the Sim β worker.
import type { SceneOptions } from '../body/mjcf';
import type { ControlGains } from '../control/gains';
import type { PredictedContact } from './decision';
import type { PredictionRequest, PredictionResult } from './sim-beta';

/**
 * Shared memory the worker writes after every chunk of a rollout: at BEAT_AT_MS when it last made progress, in ms of
 * the page's clock (performance.now() since `pageOriginMs`, the page's performance.timeOrigin), and at BEAT_CHUNK_MS
 * how long that chunk took it, ms (its own measure of its pace: a worker starved of the CPU is slow, not dead). The
 * page reads it without waiting for messages that its own busy thread may be holding up. Only on a
 * cross-origin-isolated page.
 */
export interface Heartbeat {
  lastBeatMs: Int32Array;
  pageOriginMs: number;
}
export const BEAT_AT_MS = 0;
export const BEAT_CHUNK_MS = 1;
export const HEARTBEAT_SLOTS = 2;

export type ToWorker =
  | { type: 'init'; scene: SceneOptions; gains: ControlGains; wasmUrl: string; heartbeat?: Heartbeat }
  | { type: 'predict'; req: PredictionRequest };

export type FromWorker =
  | { type: 'ready' }
  | { type: 'contact'; id: number; contact: PredictedContact }
  /** After every chunk of a rollout (ROLLOUT_CHUNK_STEPS): the worker is alive, and that chunk took it chunkMs. */
  | { type: 'progress'; id: number; chunkMs: number }
  | { type: 'result'; result: PredictionResult; wallMs: number }
  | { type: 'error'; id?: number; message: string };
