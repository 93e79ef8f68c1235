// What a touch that has just begun looks and sounds like: the hit body glows, a sound plays, and a hit on you
// flashes the screen's edge.
import type { Touch } from '../game/score';
import type { View } from '../render/view';
import { playTouch } from './sound';

/** How long the screen's edge flashes when the VH's fist lands on you, ms. */
const EDGE_FLASH_MS = 250;

export function showTouch(view: View, t: Touch): void {
  playTouch(t.kind);
  if (t.kind === 'landed') view.flash('vh', t.vhRole);
  if (t.kind === 'on you') {
    document.body.classList.add('hit-on-you');
    setTimeout(() => document.body.classList.remove('hit-on-you'), EDGE_FLASH_MS);
  }
}
