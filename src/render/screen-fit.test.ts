import { beforeAll, describe, expect, it } from 'vitest';
import { halfAxesM } from '../body/layout';
import { SimAlpha } from '../game/sim-alpha';
import type { Mujoco } from '../physics/load-mujoco';
import { nodeMujoco } from '../physics/node-mujoco';
import { controlGainsOf, DEFAULT_SETTINGS, sceneOptionsOf } from '../settings/settings';
import { avatarEye } from './eye';
import { offAxisFrustum } from './projection';
import {
  aspectMatches,
  aspectMismatch,
  correctedSize,
  fitAspect,
  onScreen,
  pixelsPerMetre,
  roundToMm,
  screenPointOf,
  testBarM,
} from './screen-fit';

const hd = { widthPx: 1280, heightPx: 720 };
const fourThree = { widthM: 1.6, heightM: 1.2 };

describe('pixels per metre and the test bar', () => {
  it('divides the window by the screen along each axis', () => {
    expect(pixelsPerMetre(hd, { widthM: 2, heightM: 1.125 })).toEqual({ x: 640, y: 640 });
    const stretched = pixelsPerMetre(hd, fourThree);
    expect(stretched.x).toBeCloseTo(800, 9);
    expect(stretched.y).toBeCloseTo(600, 9);
  });
  it('is 1 m where it fits, else whole 10 cm ticks within 80 % of the width', () => {
    expect(testBarM(2)).toBe(1);
    expect(testBarM(1.25)).toBe(1);
    expect(testBarM(1)).toBe(0.8);
    expect(testBarM(0.5)).toBe(0.4);
    expect(testBarM(0.2)).toBe(0.1);
  });
  it('corrects both sides by the measured over the drawn length', () => {
    const c = correctedSize({ widthM: 2, heightM: 1.125 }, 1, 0.95);
    expect(c.widthM).toBeCloseTo(1.9, 12);
    expect(c.heightM).toBeCloseTo(1.06875, 12);
    expect(correctedSize(fourThree, 0.5, 0.5)).toEqual(fourThree);
  });
  it('rounds to the millimetre', () => {
    expect(roundToMm(1.06875)).toBe(1.069);
    expect(roundToMm(0.1 * 3)).toBe(0.3);
  });
});

describe('aspect', () => {
  it('measures a 4:3 screen in a 16:9 window as a third too narrow', () => {
    expect(aspectMismatch(fourThree, hd)).toBeCloseTo(-0.25, 12);
    expect(aspectMatches(fourThree, hd)).toBe(false);
    expect(aspectMatches({ widthM: 1.6, heightM: 0.9 }, hd)).toBe(true);
    // 2 % off is within the tolerance, 4 % is not.
    expect(aspectMatches({ widthM: 1.6 * 1.02, heightM: 0.9 }, hd)).toBe(true);
    expect(aspectMatches({ widthM: 1.6 * 1.04, heightM: 0.9 }, hd)).toBe(false);
  });
  it('fits by keeping the width or the height', () => {
    const h = fitAspect(fourThree, hd, 'width');
    expect(h.widthM).toBe(1.6);
    expect(h.heightM).toBeCloseTo(0.9, 12);
    const w = fitAspect(fourThree, hd, 'height');
    expect(w.heightM).toBe(1.2);
    expect(w.widthM).toBeCloseTo(1.6 * (1.2 / 0.9), 12);
    expect(aspectMatches(w, hd)).toBe(true);
  });
});

describe('where a world point lands on the screen', () => {
  const screen = { widthM: 1.6, heightM: 0.9, bottomM: 0.8, distanceM: 1 };
  const eye = [1, 0.1, 1.6] as const;
  it('leaves a point on the screen plane where it is', () => {
    expect(screenPointOf(screen, eye, [0, 0.8, 0.8])).toEqual({ rightM: 0.8, upM: 0.8 });
  });
  it('puts a farther point on the same line of sight at the same spot', () => {
    const near = screenPointOf(screen, eye, [0.5, 0.3, 1.2]);
    const far = screenPointOf(screen, eye, [-2, 0.1 + 0.2 * 6, 1.6 - 0.4 * 6]);
    expect(far?.rightM).toBeCloseTo(near?.rightM ?? NaN, 12);
    expect(far?.upM).toBeCloseTo(near?.upM ?? NaN, 12);
  });
  it('agrees with the projector view’s frustum at its edges', () => {
    const f = offAxisFrustum(screen, eye[1], eye[2], 0.1);
    // The frustum's top-right corner direction (the viewer's right is world +y, forward −x), 3 m out.
    const s = 3 / f.near;
    const corner = screenPointOf(screen, eye, [eye[0] - 3, eye[1] + f.right * s, eye[2] + f.top * s]);
    expect(corner?.rightM).toBeCloseTo(screen.widthM / 2, 12);
    expect(corner?.upM).toBeCloseTo(screen.bottomM + screen.heightM, 12);
  });
  it('has nothing for a point behind the eye, and tells inside from outside', () => {
    expect(screenPointOf(screen, eye, [1.2, 0, 1])).toBeUndefined();
    expect(onScreen(screen, { rightM: 0.79, upM: 1.69 })).toBe(true);
    expect(onScreen(screen, { rightM: 0.79, upM: 1.69 }, 0.02)).toBe(false);
    expect(onScreen(screen, { rightM: 0, upM: 0.79 })).toBe(false);
  });
});

describe('the default screen', () => {
  let mj: Mujoco;
  beforeAll(async () => {
    mj = await nodeMujoco();
  });
  // The default settings' screen and scene as app/builder.ts reads them (render may not import app/).
  const s = DEFAULT_SETTINGS;
  const screen = {
    widthM: s.screenWidthM,
    heightM: s.screenHeightM,
    bottomM: s.screenBottomM,
    distanceM: s.screenDistanceM,
  };

  it('is 16:9', () => {
    expect(aspectMatches(screen, hd)).toBe(true);
    expect(aspectMismatch(screen, hd)).toBeCloseTo(0, 9);
  });

  it('shows the VH’s upper body from the avatar’s eyes: head top, pelvis and both gloves, 3 cm inside', () => {
    const alpha = new SimAlpha(mj, sceneOptionsOf(s), controlGainsOf(s));
    const headHalfHeightM = halfAxesM('head', DEFAULT_SETTINGS.heightM)[2];
    // Standing as built, and settled into the guard.
    for (const steps of [0, 3000]) {
      alpha.run(steps);
      const eye = avatarEye(alpha.bodyPos('avatar', 'head'), 'projector');
      const head = alpha.bodyPos('vh', 'head');
      const points = {
        'head top': [head[0], head[1], head[2] + headHalfHeightM],
        pelvis: alpha.bodyPos('vh', 'waist'),
        'left glove': alpha.bodyPos('vh', 'left_hand'),
        'right glove': alpha.bodyPos('vh', 'right_hand'),
      } as const;
      for (const [name, p] of Object.entries(points)) {
        const at = screenPointOf(screen, eye, [p[0], p[1], p[2]]);
        expect(at, name).toBeDefined();
        if (at)
          expect(onScreen(screen, at, 0.03), `${name} at ${at.rightM.toFixed(3)}, ${at.upM.toFixed(3)} m`).toBe(true);
      }
    }
    alpha.dispose();
  });
});
