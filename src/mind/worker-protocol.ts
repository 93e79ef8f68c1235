// Messages between the page and the Sim β worker.
import type { SceneOptions } from '../body/mjcf';
import type { ControlGains } from '../control/gains';
import type { PredictedContact } from './decision';
import type { PredictionRequest, PredictionResult } from './sim-beta';

export type ToWorker =
  | { type: 'init'; scene: SceneOptions; gains: ControlGains; wasmUrl: string }
  | { type: 'predict'; req: PredictionRequest };

export type FromWorker =
  | { type: 'ready' }
  | { type: 'contact'; id: number; contact: PredictedContact }
  /** After every chunk of a rollout (ROLLOUT_CHUNK_STEPS): the worker is alive. */
  | { type: 'progress'; id: number }
  | { type: 'result'; result: PredictionResult; wallMs: number }
  | { type: 'error'; id?: number; message: string };
