import { expect, test } from '@playwright/test';
test('loads', async ({ page }) => {
  const errors: string[] = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto('/?clock=manual&seed=1');
  await page.evaluate(() => (window as any).rvh.ready);
  const s = await page.evaluate(() => { (window as any).rvh.step(500); return (window as any).rvh.state(); });
  console.log(JSON.stringify(s.vh.head));
  await page.screenshot({ path: '/tmp/shot.png' });
  console.log(errors);
});
