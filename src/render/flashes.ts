// Hit flashes: a body a punch landed on glows for a moment.
import type * as THREE from 'three';

/** How long a hit body glows, ms, and in what colour. */
const FLASH_MS = 400;
const FLASH_COLOUR = 0xff2010;

export class Flashes {
  /** Glowing materials: until when, and frames drawn so far. */
  private readonly glowing = new Map<THREE.MeshStandardMaterial, { untilMs: number; frames: number }>();

  /**
   * Light materials up for FLASH_MS and at least two drawn frames, so a page drawing a few frames a second still
   * shows them.
   */
  start(materials: readonly THREE.MeshStandardMaterial[]): void {
    for (const m of materials) {
      m.emissive.setHex(FLASH_COLOUR);
      this.glowing.set(m, { untilMs: performance.now() + FLASH_MS, frames: 0 });
    }
  }

  /** Before each frame is drawn: put out the flashes that are over. */
  fade(): void {
    const now = performance.now();
    for (const [m, f] of this.glowing) {
      if (++f.frames > 2 && now > f.untilMs) {
        m.emissive.setHex(0);
        this.glowing.delete(m);
      }
    }
  }
}
