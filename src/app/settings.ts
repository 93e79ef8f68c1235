// User settings: defaults, validation (a bad value is refused with a message, never half-applied), and
// persistence in localStorage so a researcher's set-up survives a reload.
import type { Side } from '../body/roles';
import { DEFAULT_MIND_PARAMS, validateMindParams, type MindParams } from '../mind/params';
import { controlGains, DEFAULT_GAIN_SETTINGS, validateGainSettings, type ControlGains, type GainSettings } from '../control/gains';
import type { SpidarHostSettings } from '../devices/spidar/host';
import { parseUsbFilters } from '../devices/spidar/web-serial';

export interface Settings extends MindParams, GainSettings {
  /** Body height, m (the model regenerates). */
  heightM: number;
  /** Body weight, kg (the model regenerates). */
  weightKg: number;
  /** VH–avatar distance, m; null = the avatar's straight arm reaches the VH's head. */
  distanceM: number | null;
  /** The paper's experiment: upper bodies, pelvis held. */
  upperBody: boolean;
  /** Sim α step Δt0, ms. */
  timestepMs: number;
  /** Peak hand speed of a click-punch, m/s. */
  punchPeakSpeedMps: number;
  /** Distance of the mouse hand's plane in front of the avatar's pelvis, m (the wheel changes it). */
  mouseDepthM: number;
  /** Hand the mouse drives. */
  activeHand: Side;
  /** Sim α may fall behind real time by at most this much per frame before time is dropped, ms. */
  maxLagPerFrameMs: number;
  camera: 'user' | 'side' | 'projector';
  /** The projection screen for the life-size view, m: image width and height, bottom edge above the floor, distance from the eye. */
  screenWidthM: number;
  screenHeightM: number;
  screenBottomM: number;
  screenDistanceM: number;
  shadows: boolean;
  /** Draw the extrapolated hand path and the predicted contact point. */
  overlay: boolean;
  /** SPIDAR-H serial baud rate (a UART needs ≥ 921600 for STATE at 500 Hz; USB CDC ignores it). */
  spidarBaudRate: number;
  /** USB filters for the Connect chooser and reconnection: "vendor:product" in hex, comma separated; empty = any port. */
  spidarUsbFilters: string;
  /** Largest haptic force sent to either hand, N (4 N as the original). */
  spidarMaxForceN: number;
  /** FORCE frames per second of simulated time. */
  spidarForceRateHz: number;
  /** Wire tension range the device keeps to (CONFIG t_min, t_max), N. */
  spidarTMinN: number;
  spidarTMaxN: number;
  /** The device disarms itself without a FORCE for this long (CONFIG watchdog_ms). */
  spidarWatchdogMs: number;
  /** STATE frames per second asked of the device (CONFIG stream_hz). */
  spidarStateHz: number;
}

export const DEFAULT_SETTINGS: Settings = {
  ...DEFAULT_MIND_PARAMS,
  ...DEFAULT_GAIN_SETTINGS,
  heightM: 1.7,
  weightKg: 65,
  distanceM: null,
  upperBody: false,
  timestepMs: 1,
  punchPeakSpeedMps: 5,
  mouseDepthM: 0.35,
  activeHand: 'right',
  maxLagPerFrameMs: 50,
  camera: 'user',
  screenWidthM: 1.6,
  screenHeightM: 1.2,
  screenBottomM: 0.5,
  screenDistanceM: 1.2,
  shadows: true,
  overlay: true,
  spidarBaudRate: 921600,
  spidarUsbFilters: '',
  spidarMaxForceN: 4,
  spidarForceRateHz: 500,
  spidarTMinN: 0.5,
  spidarTMaxN: 20,
  spidarWatchdogMs: 100,
  spidarStateHz: 500,
};

type Rule = (v: unknown) => string | undefined;
const num = (lo: number, hi: number, unit: string): Rule => (v) =>
  typeof v === 'number' && Number.isFinite(v) && v >= lo && v <= hi ? undefined : `must be a number from ${lo} to ${hi} ${unit}`;
const oneOf = (...xs: unknown[]): Rule => (v) => (xs.includes(v) ? undefined : `must be one of ${xs.map(String).join(', ')}`);
const int = (lo: number, hi: number, unit: string): Rule => (v) => (Number.isInteger(v) ? num(lo, hi, unit)(v) : `must be a whole number from ${lo} to ${hi} ${unit}`);
const usbFilters: Rule = (v) => {
  if (typeof v !== 'string') return 'must be text such as "0483:5740"';
  try {
    parseUsbFilters(v);
    return undefined;
  } catch (e) {
    return (e as Error).message;
  }
};

const mindRule = (key: keyof MindParams): Rule => (v) => (typeof v === typeof DEFAULT_MIND_PARAMS[key] ? undefined : `must be a ${typeof DEFAULT_MIND_PARAMS[key]}`);
const MIND_RULES = Object.fromEntries(Object.keys(DEFAULT_MIND_PARAMS).map((k) => [k, mindRule(k as keyof MindParams)])) as Record<keyof MindParams, Rule>;

const isNumber: Rule = (v) => (typeof v === 'number' ? undefined : 'must be a number');
const GAIN_RULES = Object.fromEntries(Object.keys(DEFAULT_GAIN_SETTINGS).map((k) => [k, isNumber])) as Record<keyof GainSettings, Rule>;

const RULES: Record<keyof Settings, Rule> = {
  ...MIND_RULES,
  ...GAIN_RULES,
  heightM: num(1.2, 2.2, 'm'),
  weightKg: num(30, 150, 'kg'),
  distanceM: (v) => (v === null ? undefined : num(0.4, 2, 'm')(v)),
  upperBody: oneOf(true, false),
  timestepMs: num(0.25, 5, 'ms'),
  punchPeakSpeedMps: num(0.5, 12, 'm/s'),
  mouseDepthM: num(0.1, 0.8, 'm'),
  activeHand: oneOf('left', 'right'),
  maxLagPerFrameMs: num(5, 1000, 'ms'),
  camera: oneOf('user', 'side', 'projector'),
  screenWidthM: num(0.2, 10, 'm'),
  screenHeightM: num(0.2, 10, 'm'),
  screenBottomM: num(0, 3, 'm'),
  screenDistanceM: num(0.2, 10, 'm'),
  shadows: oneOf(true, false),
  overlay: oneOf(true, false),
  spidarBaudRate: int(1200, 4_000_000, 'baud'),
  spidarUsbFilters: usbFilters,
  spidarMaxForceN: num(0, 20, 'N'),
  spidarForceRateHz: int(250, 1000, 'Hz'),
  spidarTMinN: num(0.1, 5, 'N'),
  spidarTMaxN: num(1, 25, 'N'),
  spidarWatchdogMs: int(10, 1000, 'ms'),
  spidarStateHz: int(1, 1000, 'Hz'),
};

/** Settings that change the MuJoCo model, so the world is rebuilt when one changes. */
export const SCENE_KEYS: ReadonlySet<keyof Settings> = new Set(['heightM', 'weightKg', 'distanceM', 'upperBody', 'timestepMs', 'simBetaTimestepS', ...(Object.keys(DEFAULT_GAIN_SETTINGS) as (keyof GainSettings)[])]);

function gainSettingsOf(s: Settings): GainSettings {
  return Object.fromEntries(Object.keys(DEFAULT_GAIN_SETTINGS).map((k) => [k, s[k as keyof GainSettings]])) as unknown as GainSettings;
}

/** The controllers' gains from the settings (Sim α and the Sim β worker get the same). */
export function controlGainsOf(s: Settings): ControlGains {
  return controlGains(gainSettingsOf(s));
}

/** Settings of the predictive action model (a change rebuilds the mind). */
export const MIND_KEYS: ReadonlySet<string> = new Set(Object.keys(DEFAULT_MIND_PARAMS));

export function mindParamsOf(s: Settings): MindParams {
  return Object.fromEntries(Object.keys(DEFAULT_MIND_PARAMS).map((k) => [k, s[k as keyof MindParams]])) as unknown as MindParams;
}

/** Settings of the SPIDAR-H link (a change reaches the connected device). */
export const SPIDAR_KEYS: ReadonlySet<string> = new Set(Object.keys(DEFAULT_SETTINGS).filter((k) => k.startsWith('spidar')));

export function spidarSettingsOf(s: Settings): SpidarHostSettings {
  return {
    baudRate: s.spidarBaudRate,
    usbFilters: s.spidarUsbFilters,
    maxForceN: s.spidarMaxForceN,
    forceRateHz: s.spidarForceRateHz,
    tMinN: s.spidarTMinN,
    tMaxN: s.spidarTMaxN,
    watchdogMs: s.spidarWatchdogMs,
    stateHz: s.spidarStateHz,
  };
}

/** Relations between the SPIDAR-H settings: a tension range, and a watchdog that outlasts a few FORCE periods. */
function validateSpidarSettings(s: Settings): string[] {
  const errors: string[] = [];
  if (s.spidarTMinN >= s.spidarTMaxN) errors.push(`spidarTMinN (${s.spidarTMinN} N) must be below spidarTMaxN (${s.spidarTMaxN} N)`);
  if (s.spidarWatchdogMs < 4 * (1000 / s.spidarForceRateHz)) errors.push(`spidarWatchdogMs must be at least 4 FORCE periods (${(4000 / s.spidarForceRateHz).toFixed(0)} ms)`);
  return errors;
}

export class SettingsError extends Error {}

/** Apply a patch to settings: every key is checked first; on any error nothing changes. */
export function patchSettings(current: Settings, patch: Record<string, unknown>): Settings {
  const errors: string[] = [];
  for (const [k, v] of Object.entries(patch)) {
    const rule = RULES[k as keyof Settings];
    if (!rule) errors.push(`unknown setting "${k}"`);
    else {
      const e = rule(v);
      if (e) errors.push(`${k} ${e} (got ${JSON.stringify(v)})`);
    }
  }
  if (errors.length) throw new SettingsError(errors.join('; '));
  const next = { ...current, ...(patch as Partial<Settings>) };
  // The paper's constraints tie some parameters together (e.g. guard 0 < u < s < 1): check the result.
  const joint = [...validateMindParams(next), ...validateGainSettings(gainSettingsOf(next)), ...validateSpidarSettings(next)];
  if (joint.length) throw new SettingsError(joint.join('; '));
  return next;
}

const STORAGE_KEY = 'rvh.settings.v1';

/** Stored settings merged over the defaults; keys that no longer validate fall back to their default. */
export function loadSettings(storage: Pick<Storage, 'getItem'> | undefined): { settings: Settings; warning?: string } {
  const text = storage?.getItem(STORAGE_KEY);
  if (!text) return { settings: { ...DEFAULT_SETTINGS } };
  let settings = { ...DEFAULT_SETTINGS };
  const dropped: string[] = [];
  try {
    const stored = JSON.parse(text) as Record<string, unknown>;
    for (const [k, v] of Object.entries(stored)) {
      try {
        settings = patchSettings(settings, { [k]: v });
      } catch {
        dropped.push(k);
      }
    }
  } catch {
    return { settings, warning: 'stored settings were unreadable; using defaults' };
  }
  return { settings, warning: dropped.length ? `stored settings ignored: ${dropped.join(', ')}` : undefined };
}

export function saveSettings(storage: Pick<Storage, 'setItem'> | undefined, s: Settings): void {
  storage?.setItem(STORAGE_KEY, JSON.stringify(s));
}
