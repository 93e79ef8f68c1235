// Builds what the settings describe: the scene options, Sim α, the pool of Sim β workers (rebuilt only
// when its model would differ) and the VH's mind (predict=off in the URL turns reactions off whatever the
// settings say).
import { layout } from '../body/layout';
import type { Side } from '../body/roles';
import type { MouseGeometry } from '../input/mouse-source';
import { toVec3, type Vec3 } from '../math/vec';
import { seededRandom } from '../math/random';
import { Mind } from '../mind/mind';
import { poolSize, WorkerPool } from '../mind/worker-pool';
import type { Mujoco } from '../physics/load-mujoco';
import type { ViewOptions } from '../render/view';
import { controlGainsOf, mindParamsOf, sceneOptionsOf, type Settings } from '../settings/settings';
import { SimAlpha } from '../game/sim-alpha';
import { spawnSimBeta } from '../workers/spawn';
import type { UrlOptions } from './url-options';
import { simBetaScene } from '../mind/sim-beta-scene';

export function viewOptionsOf(s: Settings): ViewOptions {
  const screen = {
    widthM: s.screenWidthM,
    heightM: s.screenHeightM,
    bottomM: s.screenBottomM,
    distanceM: s.screenDistanceM,
  };
  return { shadows: s.shadows, camera: s.camera, screen, display: s.display };
}

export function buildSimAlpha(mj: Mujoco, s: Settings): SimAlpha {
  return new SimAlpha(mj, sceneOptionsOf(s), controlGainsOf(s));
}

/** Where the mouse can put the avatar's hands in this Sim α: the hand plane's base, the shoulders and the reach. */
export function mouseGeometry(alpha: SimAlpha, heightM: number): MouseGeometry {
  const sim = alpha.sim;
  const shoulder = (side: Side): Vec3 =>
    toVec3(sim.origin(sim.bodyId('avatar', `${side}_upper_arm`), new Float64Array(3)));
  const lay = layout(heightM);
  return {
    avatarX: alpha.bodyPos('avatar', 'waist')[0],
    vhX: alpha.bodyPos('vh', 'chest')[0],
    shoulders: { left: shoulder('left'), right: shoulder('right') },
    reachM: 0.95 * (lay.armLengthM - lay.place.hand.geomPos[2] * -1),
    guardHands: alpha.guardHands.avatar,
  };
}

/** The Sim β worker, kept while the model and gains it would load stay the same. */
export class PredictorCache {
  private key = '';
  predictor: WorkerPool | undefined;

  constructor(
    private readonly wasmUrl: string,
    private readonly onCrash: (message: string) => void,
    /** How long a worker may be silent while a prediction is due, ms (worker-predictor.ts: WORKER_SILENCE_MS). */
    private readonly silenceMs: number,
  ) {}

  for(s: Settings): WorkerPool {
    const scene = simBetaScene(sceneOptionsOf(s), s.simBetaTimestepS);
    const gains = controlGainsOf(s);
    const key = JSON.stringify({ scene, gains });
    if (this.predictor && key === this.key) return this.predictor;
    this.predictor?.dispose();
    const size = poolSize(navigator.hardwareConcurrency);
    this.predictor = new WorkerPool(scene, gains, this.wasmUrl, spawnSimBeta, this.onCrash, size, this.silenceMs);
    this.key = key;
    return this.predictor;
  }
}

export function buildMind(s: Settings, url: UrlOptions, predictor: WorkerPool): Mind {
  const params = { ...mindParamsOf(s), predictionEnabled: s.predictionEnabled && url.predict };
  return new Mind(params, predictor, seededRandom(url.seed), url.manualClock, url.seed);
}
