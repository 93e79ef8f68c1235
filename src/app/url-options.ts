// URL parameters: clock=manual (only rvh.step advances time), seed=N (all randomness seeded), predict=off,
// device=emulated (an emulated SPIDAR-H behind a fake navigator.serial).
import { fill } from '../i18n/catalog';
import type { Label } from '../i18n/lang';
import { APP_TEXT } from './app-text';

export interface UrlOptions {
  manualClock: boolean;
  seed: number;
  /** predict=off: the VH does not react (the paper's "no reaction" condition). */
  predict: boolean;
  /** Where "Connect SPIDAR-H" looks: the browser's Web Serial, or the emulated device. */
  device: 'serial' | 'emulated';
  errors: Label[];
}

const choiceError = (param: string, value: string, choices: string, fallback: string): Label =>
  fill(APP_TEXT.urlChoice, { param, value, choices, fallback });

export function parseUrlOptions(search: string): UrlOptions {
  const q = new URLSearchParams(search);
  const errors: Label[] = [];
  const clock = q.get('clock') ?? 'realtime';
  if (clock !== 'manual' && clock !== 'realtime')
    errors.push(choiceError('clock', clock, '"manual", "realtime"', 'realtime'));
  const seedText = q.get('seed');
  let seed = Date.now() >>> 0;
  if (seedText !== null) {
    if (/^\d+$/.test(seedText)) seed = Number(seedText) >>> 0;
    else errors.push(fill(APP_TEXT.urlSeed, { value: seedText, fallback: seed }));
  }
  const predict = q.get('predict') ?? 'on';
  if (predict !== 'on' && predict !== 'off') errors.push(choiceError('predict', predict, '"on", "off"', 'on'));
  const device = q.get('device') ?? 'serial';
  if (device !== 'serial' && device !== 'emulated')
    errors.push(choiceError('device', device, '"serial", "emulated"', 'serial'));
  return {
    manualClock: clock === 'manual',
    seed,
    predict: predict !== 'off',
    device: device === 'emulated' ? 'emulated' : 'serial',
    errors,
  };
}
