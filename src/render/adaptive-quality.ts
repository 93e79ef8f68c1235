// Adaptive quality: drawing must not starve Sim α, which shares the page's main thread. When frames come further
// apart than their budget the pixel ratio goes down (then the shadows go off); when there is room it comes back.
export interface Quality {
  pixelRatio: number;
  shadows: boolean;
}

/** The pixel ratio stays within these; a step changes it by this factor. */
export const MIN_PIXEL_RATIO = 0.25;
const STEP = 0.8;
/** The smoothing of the measured draw time (a share of the newest frame). */
const SMOOTHING = 0.2;

export class AdaptiveQuality {
  /** Smoothed frame time, ms. */
  drawMs = 0;
  quality: Quality;

  constructor(
    private readonly maxPixelRatio: number,
    /** Whether the user wants shadows at all. */
    private readonly shadowsWanted: boolean,
  ) {
    this.quality = { pixelRatio: maxPixelRatio, shadows: shadowsWanted };
  }

  /**
   * One frame's time against its budget; the quality for the next frames. It goes down when the smoothed time
   * is over budget, up when under half of it, so it does not flicker between two levels.
   */
  frame(drawMs: number, budgetMs: number): Quality {
    this.drawMs = this.drawMs === 0 ? drawMs : this.drawMs + SMOOTHING * (drawMs - this.drawMs);
    const q = this.quality;
    if (this.drawMs > budgetMs) {
      if (q.pixelRatio > MIN_PIXEL_RATIO)
        this.set({ ...q, pixelRatio: Math.max(MIN_PIXEL_RATIO, q.pixelRatio * STEP) });
      else if (q.shadows) this.set({ ...q, shadows: false });
    } else if (this.drawMs < budgetMs / 2) {
      if (!q.shadows && this.shadowsWanted) this.set({ ...q, shadows: true });
      else if (q.pixelRatio < this.maxPixelRatio)
        this.set({ ...q, pixelRatio: Math.min(this.maxPixelRatio, q.pixelRatio / STEP) });
    }
    return this.quality;
  }

  /** A change restarts the smoothing, so one change is judged before the next. */
  private set(q: Quality): void {
    this.quality = q;
    this.drawMs = 0;
  }
}
