import { describe, expect, it } from 'vitest';
import type { Vec3 } from '../math/vec';
import { ViewCamera } from './view-camera';

describe('where a world point falls on the page', () => {
  const screen = { widthM: 1.6, heightM: 0.9, bottomM: 0.8, distanceM: 2 };
  const rect = { left: 10, top: 20, width: 800, height: 450 };
  const eye: Vec3 = [1.2, 0.15, 1.6];
  const vhChest: Vec3 = [0, 0, 1.3];

  it('puts the point the user camera looks at in the canvas centre', () => {
    const cam = new ViewCamera('user', screen);
    cam.setAspect(rect.width / rect.height);
    cam.place(eye, vhChest);
    const p = cam.screenPoint([vhChest[0], vhChest[1], (vhChest[2] + eye[2]) / 2], rect);
    expect(p.x).toBeCloseTo(rect.left + rect.width / 2, 6);
    expect(p.y).toBeCloseTo(rect.top + rect.height / 2, 6);
  });

  it('maps the projector screen’s corners onto the canvas corners, wherever the eye is', () => {
    const cam = new ViewCamera('projector', screen);
    cam.place(eye, vhChest);
    // The screen faces the avatar (which faces −x), centred on y = 0; seen from the eye, its right is +y.
    const x = eye[0] - screen.distanceM;
    const bottomLeft = cam.screenPoint([x, -screen.widthM / 2, screen.bottomM], rect);
    const topRight = cam.screenPoint([x, screen.widthM / 2, screen.bottomM + screen.heightM], rect);
    expect(bottomLeft.x).toBeCloseTo(rect.left, 6);
    expect(bottomLeft.y).toBeCloseTo(rect.top + rect.height, 6);
    expect(topRight.x).toBeCloseTo(rect.left + rect.width, 6);
    expect(topRight.y).toBeCloseTo(rect.top, 6);
  });
});
