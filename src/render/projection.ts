// Life-size projection (docs/design-notes.md §5): the projection screen is a window into the world. The camera sits at
// the user's eye, looks straight at the screen plane, and its frustum passes through the screen's edges,
// so a body 1 m tall behind the screen is drawn 1 m tall on it, wherever the eye is (an off-axis frustum).

export interface ProjectionScreen {
  /** Visible width and height of the projected image, m. */
  widthM: number;
  heightM: number;
  /** Height of the image's bottom edge above the floor, m. */
  bottomM: number;
  /** Distance from the user's eye to the screen, m. */
  distanceM: number;
}

export interface Frustum {
  left: number;
  right: number;
  top: number;
  bottom: number;
  near: number;
}

/**
 * The frustum at `near` for an eye at lateral offset `eyeRightM` from the screen's centre line and height
 * `eyeUpM` above the floor (the screen's centre line is the avatar's, y = 0 in the world).
 */
export function offAxisFrustum(screen: ProjectionScreen, eyeRightM: number, eyeUpM: number, near: number): Frustum {
  const k = near / screen.distanceM;
  return {
    left: (-screen.widthM / 2 - eyeRightM) * k,
    right: (screen.widthM / 2 - eyeRightM) * k,
    bottom: (screen.bottomM - eyeUpM) * k,
    top: (screen.bottomM + screen.heightM - eyeUpM) * k,
    near,
  };
}
