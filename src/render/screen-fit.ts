// Fitting the life-size projection to a real screen: how many pixels a metre takes on the calibrated screen, the
// test pattern's bar and its correction from a tape measure, the screen's aspect against the window's, and where
// a world point lands on the screen (the projector view's own geometry, as offAxisFrustum draws it).
import type { ProjectionScreen } from './projection';

/** The window (the canvas fills it), CSS px. */
export interface WindowPx {
  widthPx: number;
  heightPx: number;
}

/** A screen whose aspect differs from the window's by more than this (relative) is drawn visibly stretched. */
export const ASPECT_TOLERANCE = 0.03;
/** The test pattern's bar: 1 m where it fits, else the longest whole number of ticks that does, m. */
export const TEST_BAR_M = 1;
/** The pattern's ticks, m. */
export const TICK_M = 0.1;
/** The bar takes at most this share of the screen's width, so its ends stay clear of the edges. */
const BAR_MAX_SHARE = 0.8;

/**
 * CSS px per metre along each axis: the projector view maps the whole screen onto the whole window, so they are
 * equal only when the two aspects agree.
 */
export function pixelsPerMetre(
  win: WindowPx,
  screen: Pick<ProjectionScreen, 'widthM' | 'heightM'>,
): {
  x: number;
  y: number;
} {
  return { x: win.widthPx / screen.widthM, y: win.heightPx / screen.heightM };
}

/** The test bar's length on a screen this wide, m: TEST_BAR_M, or fewer whole ticks on a narrow screen. */
export function testBarM(screenWidthM: number): number {
  if (TEST_BAR_M <= BAR_MAX_SHARE * screenWidthM) return TEST_BAR_M;
  return roundToMm(Math.max(1, Math.floor((BAR_MAX_SHARE * screenWidthM) / TICK_M + 1e-9)) * TICK_M);
}

/**
 * The screen's size from a measured bar: drawn `barM` long on the current calibration, it measured `measuredM`,
 * so the whole image is that much larger or smaller (projector pixels are square: both sides scale alike).
 */
export function correctedSize(
  screen: Pick<ProjectionScreen, 'widthM' | 'heightM'>,
  barM: number,
  measuredM: number,
): { widthM: number; heightM: number } {
  const ratio = measuredM / barM;
  return { widthM: screen.widthM * ratio, heightM: screen.heightM * ratio };
}

/** Screen aspect over window aspect, minus 1: 0 when they match, +0.33 for a 16:9 screen in a 4:3 window. */
export function aspectMismatch(screen: Pick<ProjectionScreen, 'widthM' | 'heightM'>, win: WindowPx): number {
  return screen.widthM / screen.heightM / (win.widthPx / win.heightPx) - 1;
}

export function aspectMatches(screen: Pick<ProjectionScreen, 'widthM' | 'heightM'>, win: WindowPx): boolean {
  return Math.abs(aspectMismatch(screen, win)) <= ASPECT_TOLERANCE;
}

/** The screen refitted to the window's aspect, keeping its width (the height follows) or its height. */
export function fitAspect(
  screen: Pick<ProjectionScreen, 'widthM' | 'heightM'>,
  win: WindowPx,
  keep: 'width' | 'height',
): { widthM: number; heightM: number } {
  const aspect = win.widthPx / win.heightPx;
  return keep === 'width'
    ? { widthM: screen.widthM, heightM: screen.widthM / aspect }
    : { widthM: screen.heightM * aspect, heightM: screen.heightM };
}

/** To the millimetre, as a tape reads (and so a settings field shows a short number). */
export function roundToMm(m: number): number {
  return Math.round(m * 1000) / 1000;
}

/**
 * Where the line from the eye through a world point (MuJoCo frame) meets the screen: the viewer faces −x, the
 * screen stands `distanceM` ahead, its centre line at y = 0; `rightM` from the centre line (world +y is the viewer's
 * right), `upM` above the floor. Undefined for a point not in front of the eye.
 */
export function screenPointOf(
  screen: ProjectionScreen,
  eye: readonly [number, number, number],
  point: readonly [number, number, number],
): { rightM: number; upM: number } | undefined {
  const depthM = eye[0] - point[0];
  if (depthM <= 0) return undefined;
  const k = screen.distanceM / depthM;
  return { rightM: eye[1] + (point[1] - eye[1]) * k, upM: eye[2] + (point[2] - eye[2]) * k };
}

/** Whether a screen point is on the image, at least `marginM` inside its edges. */
export function onScreen(screen: ProjectionScreen, p: { rightM: number; upM: number }, marginM = 0): boolean {
  return (
    Math.abs(p.rightM) <= screen.widthM / 2 - marginM &&
    p.upM >= screen.bottomM + marginM &&
    p.upM <= screen.bottomM + screen.heightM - marginM
  );
}
