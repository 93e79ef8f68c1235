// The page's input: the pointer drives the mouse source (move) and throws click-punches at the point under the
// cursor (on a touch screen: drag moves the hand, a tap punches), the wheel moves the hand plane, keys and buttons
// switch hands, cycle the cameras, reset, pause and single-step, replay the last exchange, go fullscreen, present
// (HUD and panels hidden) and show the help.
import { notify } from '../ui/messages';
import { activeHandText } from '../ui/page-text';
import { APP_TEXT } from './app-text';
import type { MouseSource } from '../input/mouse-source';
import { add, dist, scale } from '../math/vec';
import type { View } from '../render/view';
import type { Settings } from '../settings/settings';
import type { SimAlpha } from '../game/sim-alpha';
import type { Stepper } from '../game/stepper';

/** A click-punch aims this far beyond the surface point, so the fist lands rather than stops at the skin, m. */
const PUNCH_FOLLOW_THROUGH_M = 0.05;
/** A click-punch shorter than this is no punch: the click is refused in words, m. */
const MIN_PUNCH_M = 0.05;
/** One wheel notch moves the hand plane this far, m. */
const WHEEL_DEPTH_STEP_M = 0.02;
/** A touch is a tap (a punch) when it lifts within this long and this near where it began; else it was a drag. */
const TAP_MAX_MS = 300;
const TAP_MAX_PX = 12;
/** The V key's cycle of cameras. */
const NEXT_CAMERA: Record<Settings['camera'], Settings['camera']> = {
  user: 'side',
  side: 'projector',
  projector: 'user',
};

export interface PageInputParts {
  view: View;
  mouse: MouseSource;
  alpha: () => SimAlpha;
  settings: () => Settings;
  applySettings: (patch: Partial<Settings>) => void;
  stepper: Stepper;
  /** Play the last exchange (L, the button); Esc ends it. */
  replay: () => void;
  stopReplay: () => void;
}

/** Presentation: the HUD, the panel and the messages hidden (a class on <body>); Esc ends it. */
export function setPresenting(on: boolean): void {
  document.body.classList.toggle('presenting', on);
}

function toggleHelp(open?: boolean): void {
  const help = document.getElementById('help');
  if (help) help.hidden = !(open ?? help.hidden);
}

function requestFullscreen(): void {
  if (document.fullscreenElement) void document.exitFullscreen();
  else document.documentElement.requestFullscreen().catch(() => undefined);
}

export function wirePageInput(p: PageInputParts): void {
  const { view, mouse } = p;
  const canvas = view.canvas;
  const ndc = (ev: MouseEvent): [number, number] => {
    const r = canvas.getBoundingClientRect();
    return [((ev.clientX - r.left) / r.width) * 2 - 1, -((ev.clientY - r.top) / r.height) * 2 + 1];
  };
  const moveHand = (ev: PointerEvent) => {
    const ray = view.pointerRay(...ndc(ev));
    mouse.pointerMoved(ray.origin, ray.dir);
  };
  canvas.addEventListener('pointermove', moveHand);
  canvas.addEventListener('pointerleave', () => mouse.release());
  // A click on the VH punches through the point clicked; a click off it punches towards the point under the cursor at
  // the VH's distance, or, where that is no farther than the hand already is, says so and does nothing.
  const punchAt = (ev: PointerEvent) => {
    const [x, y] = ndc(ev);
    const picked = view.pickVh(x, y);
    const ray = view.pointerRay(x, y);
    const target = picked
      ? add(picked.point, scale(picked.dir, PUNCH_FOLLOW_THROUGH_M))
      : mouse.vhDistancePoint(ray.origin, ray.dir);
    const alpha = p.alpha();
    const hand = mouse.activeHand;
    if (!target || dist(target, alpha.userHand(hand).pos) < MIN_PUNCH_M) {
      notify(APP_TEXT.clickOff, 'info', 3000);
      return;
    }
    alpha.punch({ hand, target, peakSpeedMps: p.settings().punchPeakSpeedMps });
  };
  // A touch has no hover: where the finger goes down, the hand goes; it punches only if the touch was a tap.
  let touchDown: { ms: number; x: number; y: number } | undefined;
  canvas.addEventListener('pointerdown', (ev) => {
    if (ev.pointerType === 'touch') {
      touchDown = { ms: ev.timeStamp, x: ev.clientX, y: ev.clientY };
      moveHand(ev);
    } else if (ev.button === 0) punchAt(ev);
  });
  canvas.addEventListener('pointerup', (ev) => {
    if (ev.pointerType !== 'touch' || !touchDown) return;
    const tap =
      ev.timeStamp - touchDown.ms <= TAP_MAX_MS &&
      Math.hypot(ev.clientX - touchDown.x, ev.clientY - touchDown.y) <= TAP_MAX_PX;
    touchDown = undefined;
    if (tap) punchAt(ev);
  });
  canvas.addEventListener(
    'wheel',
    (ev) => {
      ev.preventDefault();
      p.applySettings({ mouseDepthM: mouse.depthAfter(ev.deltaY > 0 ? -WHEEL_DEPTH_STEP_M : WHEEL_DEPTH_STEP_M) });
    },
    { passive: false },
  );
  const switchHand = () => p.applySettings({ activeHand: mouse.otherHand() });
  const reset = () => p.alpha().reset();
  const pause = () => (p.stepper.paused = !p.stepper.paused);
  const on = (id: string, run: () => void) => document.getElementById(id)?.addEventListener('click', run);
  on('switch-hand', switchHand);
  on('reset', reset);
  on('pause', pause);
  on('reset-score', () => p.alpha().resetScore());
  const panel = document.getElementById('panel');
  const toggle = document.getElementById('panel-toggle');
  // The phone layout's bottom sheet (the button is hidden on wider screens, where the panel always shows).
  panel?.classList.add('collapsed');
  on('panel-toggle', () => {
    const open = panel?.classList.toggle('collapsed') === false;
    toggle?.setAttribute('aria-expanded', String(open));
  });
  on('fullscreen', requestFullscreen);
  on('present', () => setPresenting(true));
  on('help-open', () => toggleHelp(true));
  on('help-close', () => toggleHelp(false));
  on('replay', p.replay);
  window.addEventListener('keydown', (ev) => {
    if (ev.target instanceof HTMLInputElement || ev.target instanceof HTMLSelectElement) return;
    const key = ev.key.toLowerCase();
    if (key === 'h') switchHand();
    else if (key === 'r') reset();
    else if (key === 'v') p.applySettings({ camera: NEXT_CAMERA[p.settings().camera] });
    else if (key === ' ') {
      ev.preventDefault();
      pause();
    } else if (key === '.') p.stepper.singleStep(performance.now());
    else if (key === 'f') requestFullscreen();
    else if (key === 'p') setPresenting(!document.body.classList.contains('presenting'));
    else if (key === '?') toggleHelp();
    else if (key === 'l') p.replay();
    else if (key === 'escape') {
      p.stopReplay();
      setPresenting(false);
      toggleHelp(false);
    }
  });
}

/** The hand button's label. */
export function showActiveHand(mouse: MouseSource): void {
  const b = document.getElementById('switch-hand');
  if (b) b.textContent = activeHandText(mouse.activeHand);
}
