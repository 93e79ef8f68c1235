import { expect, type Page } from '@playwright/test';
import type { RvhApi } from '../src/app/automation';

declare global {
  interface Window {
    rvh: RvhApi;
  }
}

/** Open the app under the manual clock with a fixed seed and wait until rvh is ready; collects console errors. */
export async function openApp(page: Page, query = 'clock=manual&seed=7'): Promise<string[]> {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`/?${query}`);
  await page.evaluate(() => window.rvh.ready);
  await expect(page.locator('#loading')).toBeHidden();
  return errors;
}

export const distance = (a: number[], b: number[]) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
