// Drawing against Sim α in headless Chromium (SwiftShader: no GPU): the real-time factor and the frame rate of
// the page at 1280×720 and 1920×1080, with adaptive quality off and on. Figures are printed, never asserted.
import type { RvhApi } from '../src/app/automation';
import { withChromium } from './chromium';

declare global {
  interface Window {
    rvh: RvhApi;
  }
}

export interface RenderFigure {
  width: number;
  height: number;
  adaptive: boolean;
  realTimeFactor: number;
  fps: number;
}

const WARM_UP_MS = 4000;
const MEASURE_MS = 6000;

export async function benchRender(): Promise<RenderFigure[]> {
  return withChromium(5198, async (browser, url) => {
    const out: RenderFigure[] = [];
    for (const [width, height] of [
      [1280, 720],
      [1920, 1080],
    ]) {
      for (const adaptive of [false, true]) {
        const page = await browser.newPage({ viewport: { width, height } });
        await page.goto(`${url}?seed=7`);
        await page.evaluate(() => window.rvh.ready);
        await page.evaluate((adaptive) => {
          window.rvh.settings.adaptiveQuality = adaptive;
          window.rvh.settings.spontaneousAttacks = false;
        }, adaptive);
        await page.waitForTimeout(WARM_UP_MS);
        // A string, so the bundler's helper names do not reach the page.
        const f = await page.evaluate<Pick<RenderFigure, 'realTimeFactor' | 'fps'>>(`(async () => {
          let frames = 0;
          let counting = true;
          const count = () => { frames++; if (counting) requestAnimationFrame(count); };
          requestAnimationFrame(count);
          const sim0 = window.rvh.state().time;
          const wall0 = performance.now();
          await new Promise((r) => setTimeout(r, ${MEASURE_MS}));
          counting = false;
          const wallS = (performance.now() - wall0) / 1000;
          return { realTimeFactor: (window.rvh.state().time - sim0) / wallS, fps: frames / wallS };
        })()`);
        out.push({ width, height, adaptive, ...f });
        await page.close();
      }
    }
    return out;
  });
}
